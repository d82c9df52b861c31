//! A small XML element tree over quick-xml, for the documents exo-cosim reads by hand (SSP's
//! `.ssd` and `.ssv`, OpenSim's `.osim`) and for the well-formedness pre-check of
//! `modelDescription.xml`.
//!
//! - Every element keeps its qualified name, its attributes (unescaped, in document order), its
//!   text content (all text and CDATA directly inside it, entities resolved, trimmed) and the
//!   1-based line and column (in characters) of its start tag. Lines are counted in one forward
//!   pass over the document, so reading is linear in its size.
//! - Hostile input gets an [`Error`] naming the file and line, never a crash: elements nested
//!   deeper than [`Limits::max_depth`] (default [`DEFAULT_MAX_DEPTH`]) and documents larger than
//!   [`Limits::max_bytes`] (default [`DEFAULT_MAX_BYTES`]) are refused. Nothing recurses over the
//!   tree: not the reader, not [`Element::descendants`], not dropping an [`Element`].
//! - A UTF-8 byte-order mark is skipped (lines and columns count from after it); a UTF-16 one,
//!   or an XML declaration naming an encoding that is not ASCII-compatible, is refused.
//! - The document must be well formed: one root element, matching end tags, no text outside
//!   the root, the XML declaration (if any) before the root.
//!
//! Names keep their prefix (`ssd:Component`); [`Element::local_name`], [`Element::attr`],
//! [`Element::child`] and [`Element::children_named`] compare local names, so documents with
//! other prefixes for the same namespaces still read.
#![warn(missing_docs)]

mod cursor;
mod doc;
mod reader;
#[cfg(test)]
mod tests;

use std::path::Path;

pub use doc::{Children, Document, Node};
pub use reader::{check, parse, parse_bytes, parse_with};

/// How deep elements may nest unless the caller says otherwise. The documents read here nest a
/// few tens of levels at most (an OpenSim model about 12, an SSD about 10).
pub const DEFAULT_MAX_DEPTH: usize = 256;

/// The largest document read unless the caller says otherwise (256 MiB).
pub const DEFAULT_MAX_BYTES: usize = 256 << 20;

/// What a document may demand of the reader.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Deepest element nesting accepted; the root element is at depth 1.
    pub max_depth: usize,
    /// Largest document, in bytes (after the byte-order mark).
    pub max_bytes: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_depth: DEFAULT_MAX_DEPTH, max_bytes: DEFAULT_MAX_BYTES }
    }
}

/// What kind of fault an [`Error`] reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The document is not well-formed XML (message starts with "malformed XML").
    Syntax,
    /// Elements nest deeper than [`Limits::max_depth`].
    TooDeep,
    /// The document is larger than [`Limits::max_bytes`].
    TooLarge,
    /// Not UTF-8 (a UTF-16 byte-order mark, invalid bytes, another declared encoding).
    Encoding,
}

/// A document that cannot be read, with where: `file:line: message`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}:{line}: {message}")]
pub struct Error {
    /// The document as the caller named it.
    pub file: String,
    /// 1-based line of the fault.
    pub line: usize,
    /// 1-based column (in characters) of the fault.
    pub column: usize,
    /// What kind of fault it is.
    pub kind: ErrorKind,
    /// The fault, in words (without the file and line).
    pub message: String,
}

/// One element of a document.
///
/// Dropping an element frees its subtree without recursion, however deep it is. `Debug` does
/// recurse: print only trees the reader built (their depth is bounded by [`Limits`]).
#[derive(Debug, Default)]
pub struct Element {
    /// Qualified name as written (`ssd:Component`).
    pub name: String,
    /// Attributes in document order: qualified name, unescaped value.
    pub attrs: Vec<(String, String)>,
    /// The text directly inside the element (children's text excluded), trimmed.
    pub text: String,
    /// The child elements in document order.
    pub children: Vec<Element>,
    /// 1-based line of the start tag.
    pub line: usize,
    /// 1-based column (in characters) of the start tag's `<`.
    pub column: usize,
}

fn local(name: &str) -> &str {
    match name.bytes().rposition(|b| b == b':') {
        Some(colon) => &name[colon + 1..],
        None => name,
    }
}

/// The value of the attribute with this local name, namespace declarations excluded.
fn find_attr<'a>(
    mut attrs: impl Iterator<Item = (&'a str, &'a str)>,
    name: &str,
) -> Option<&'a str> {
    attrs.find(|(k, _)| !k.starts_with("xmlns") && local(k) == name).map(|(_, v)| v)
}

impl Element {
    /// An element with no attributes, text or children.
    pub fn new(name: impl Into<String>, line: usize, column: usize) -> Self {
        Element {
            name: name.into(),
            attrs: Vec::new(),
            text: String::new(),
            children: Vec::new(),
            line,
            column,
        }
    }

    /// The name without its prefix (`Component` for `ssd:Component`).
    pub fn local_name(&self) -> &str {
        local(&self.name)
    }

    /// Attribute by local name (namespace declarations excluded).
    pub fn attr(&self, name: &str) -> Option<&str> {
        find_attr(self.attrs.iter().map(|(k, v)| (k.as_str(), v.as_str())), name)
    }

    /// The first child with this local name.
    pub fn child(&self, local_name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.local_name() == local_name)
    }

    /// The children with this local name, in document order.
    pub fn children_named<'a>(
        &'a self,
        local_name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.local_name() == local_name)
    }

    /// All descendants, depth first in document order (the element itself excluded).
    pub fn descendants(&self) -> Descendants<'_> {
        Descendants { stack: vec![self.children.iter()] }
    }

    /// The descendants with this local name, in document order.
    pub fn descendants_named<'a>(
        &'a self,
        local_name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.descendants().filter(move |c| c.local_name() == local_name)
    }
}

impl Drop for Element {
    fn drop(&mut self) {
        // Each element is dropped with its children already moved out, so the drop glue never
        // recurses more than one level.
        let mut pending = std::mem::take(&mut self.children);
        while let Some(mut el) = pending.pop() {
            pending.append(&mut el.children);
        }
    }
}

/// Iterator of [`Element::descendants`]: an explicit stack, no recursion.
pub struct Descendants<'a> {
    stack: Vec<std::slice::Iter<'a, Element>>,
}

impl<'a> Iterator for Descendants<'a> {
    type Item = &'a Element;

    fn next(&mut self) -> Option<&'a Element> {
        loop {
            let top = self.stack.last_mut()?;
            match top.next() {
                Some(el) => {
                    self.stack.push(el.children.iter());
                    return Some(el);
                }
                None => {
                    self.stack.pop();
                }
            }
        }
    }
}

/// Reads a file for [`parse_bytes`], refusing one larger than `limits.max_bytes` without
/// reading more than one byte past the limit. Only a regular file is read: a FIFO, a device
/// (`/dev/stdin` on a terminal or a pipe), a directory or a socket is refused before it is
/// opened, and the file is opened non-blocking and checked again, so that a FIFO swapped in
/// between cannot block the open or the read.
pub fn read_file(path: &Path, limits: &Limits) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    check_regular_file(path)?;
    let file = open_nonblocking(path)?;
    regular_file(&file.metadata()?.file_type())?;
    let mut bytes = Vec::new();
    // The byte-order mark does not count against the limit.
    let cap = limits.max_bytes.saturating_add(4) as u64;
    file.take(cap).read_to_end(&mut bytes)?;
    if bytes.len() as u64 >= cap {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("the file is larger than the limit of {} bytes", limits.max_bytes),
        ));
    }
    Ok(bytes)
}

/// Refuses a path that is not a regular file (a FIFO, a device, a directory, a socket), without
/// opening it: reading a FIFO or a terminal would block until something writes to it.
pub fn check_regular_file(path: &Path) -> std::io::Result<()> {
    regular_file(&std::fs::metadata(path)?.file_type())
}

/// Opens for reading with `O_NONBLOCK`: opening a FIFO that has no writer returns at once.
/// Reads of a regular file are not affected by the flag.
fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::custom_flags(&mut options, libc::O_NONBLOCK);
    options.open(path)
}

/// `Ok` for a regular file; otherwise an error saying what the path is instead.
fn regular_file(t: &std::fs::FileType) -> std::io::Result<()> {
    if t.is_file() {
        return Ok(());
    }
    let what = if t.is_dir() { "a directory" } else { special_file_kind(t) };
    Err(std::io::Error::new(
        std::io::ErrorKind::InvalidInput,
        format!("not a regular file but {what}; only regular files are read"),
    ))
}

#[cfg(unix)]
fn special_file_kind(t: &std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if t.is_fifo() {
        "a FIFO (named pipe)"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "a special file"
    }
}

#[cfg(not(unix))]
fn special_file_kind(_: &std::fs::FileType) -> &'static str {
    "a special file"
}
