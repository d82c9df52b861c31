//! A document read into one flat table of elements in document order, borrowing names,
//! attribute values and text from the document's text: reading it allocates a few growing
//! tables, not a string per name.

use std::borrow::Cow;

use crate::{find_attr, local, Element};

/// A document read with [`Document::parse`]: every element, in document order (the root
/// first), with what it borrows from the text `'t`. [`Document::root`] walks it.
#[derive(Debug, Default)]
pub struct Document<'t> {
    pub(crate) nodes: Vec<Entry<'t>>,
    /// Every element's attributes, element after element: qualified name, unescaped value
    /// (borrowed unless it had a character or entity reference).
    pub(crate) attrs: Vec<(&'t str, Cow<'t, str>)>,
}

/// One element of a [`Document`].
#[derive(Debug)]
pub(crate) struct Entry<'t> {
    pub(crate) name: &'t str,
    /// Its attributes: `attrs[first_attr..end_attr]`.
    pub(crate) first_attr: usize,
    pub(crate) end_attr: usize,
    /// The text directly inside it, trimmed (borrowed unless it came in several pieces).
    pub(crate) text: Cow<'t, str>,
    /// One past the index of its last descendant: its subtree is `index..end`.
    pub(crate) end: usize,
    pub(crate) line: usize,
    pub(crate) column: usize,
}

impl<'t> Document<'t> {
    /// The root element (an empty document, which no reader returns, has none).
    pub fn root(&self) -> Node<'_> {
        Node { doc: self, i: 0 }
    }
}

/// An element of a [`Document`]: a cheap copyable handle.
#[derive(Clone, Copy)]
pub struct Node<'d> {
    doc: &'d Document<'d>,
    i: usize,
}

impl std::fmt::Debug for Node<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "<{}> at line {}", self.name(), self.line())
    }
}

impl<'d> Node<'d> {
    fn entry(&self) -> &'d Entry<'d> {
        &self.doc.nodes[self.i]
    }

    /// Qualified name as written (`ssd:Component`).
    pub fn name(&self) -> &'d str {
        self.entry().name
    }

    /// The name without its prefix (`Component` for `ssd:Component`).
    pub fn local_name(&self) -> &'d str {
        local(self.entry().name)
    }

    /// Attributes in document order: qualified name, unescaped value.
    pub fn attrs(&self) -> impl Iterator<Item = (&'d str, &'d str)> + 'd {
        let e = self.entry();
        self.doc.attrs[e.first_attr..e.end_attr].iter().map(|(k, v)| (*k, v.as_ref()))
    }

    /// Attribute by local name (namespace declarations excluded), as [`Element::attr`].
    pub fn attr(&self, name: &str) -> Option<&'d str> {
        find_attr(self.attrs(), name)
    }

    /// The text directly inside the element (children's text excluded), trimmed.
    pub fn text(&self) -> &'d str {
        self.entry().text.as_ref()
    }

    /// 1-based line of the start tag.
    pub fn line(&self) -> usize {
        self.entry().line
    }

    /// 1-based column (in characters) of the start tag's `<`.
    pub fn column(&self) -> usize {
        self.entry().column
    }

    /// The child elements in document order.
    pub fn children(&self) -> Children<'d> {
        Children { doc: self.doc, next: self.i + 1, end: self.entry().end }
    }

    /// The first child with this local name.
    pub fn child(&self, local_name: &str) -> Option<Node<'d>> {
        self.children().find(|c| c.local_name() == local_name)
    }

    /// The children with this local name, in document order.
    pub fn children_named<'a>(&self, local_name: &'a str) -> impl Iterator<Item = Node<'d>> + 'a
    where
        'd: 'a,
    {
        self.children().filter(move |c| c.local_name() == local_name)
    }

    /// All descendants, depth first in document order (the element itself excluded).
    pub fn descendants(&self) -> impl Iterator<Item = Node<'d>> + 'd {
        let doc = self.doc;
        (self.i + 1..self.entry().end).map(move |i| Node { doc, i })
    }

    /// The descendants with this local name, in document order.
    pub fn descendants_named<'a>(&self, local_name: &'a str) -> impl Iterator<Item = Node<'d>> + 'a
    where
        'd: 'a,
    {
        self.descendants().filter(move |c| c.local_name() == local_name)
    }

    /// The element and its subtree as an owned [`Element`] tree (built without recursion,
    /// from the last element back, so that each one's children are complete when it is
    /// reached).
    pub fn to_element(&self) -> Element {
        // Finished subtrees waiting for their parent, the first in document order on top.
        let mut done: Vec<(usize, Element)> = Vec::new();
        for i in (self.i..self.entry().end).rev() {
            let node = Node { doc: self.doc, i };
            let e = node.entry();
            let mut el = Element::new(e.name, e.line, e.column);
            el.attrs = node.attrs().map(|(k, v)| (k.to_owned(), v.to_owned())).collect();
            el.text = e.text.as_ref().to_owned();
            while let Some((_, child)) = done.pop_if(|(j, _)| *j < e.end) {
                el.children.push(child);
            }
            done.push((i, el));
        }
        done.pop().map(|(_, el)| el).unwrap_or_default()
    }
}

/// Iterator of [`Node::children`]: from one child to the element after its subtree.
pub struct Children<'d> {
    doc: &'d Document<'d>,
    next: usize,
    end: usize,
}

impl<'d> Iterator for Children<'d> {
    type Item = Node<'d>;

    fn next(&mut self) -> Option<Node<'d>> {
        if self.next >= self.end {
            return None;
        }
        let node = Node { doc: self.doc, i: self.next };
        self.next = node.entry().end;
        Some(node)
    }
}
