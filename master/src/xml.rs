//! A small element tree over quick-xml, with line numbers, for the SSP files.
//!
//! SSP documents carry everything in attributes, so text content is dropped. Names keep their
//! prefix (`ssd:Component`); lookups use the local name, so documents with other prefixes for
//! the same namespaces still read.

use crate::error::Error;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Qualified name as written.
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// 1-based line of the start tag.
    pub line: usize,
}

fn local(name: &str) -> &str {
    name.rsplit(':').next().unwrap_or(name)
}

impl Element {
    pub fn local_name(&self) -> &str {
        local(&self.name)
    }

    /// Attribute by local name (namespace declarations excluded).
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| !k.starts_with("xmlns") && local(k) == name)
            .map(|(_, v)| v.as_str())
    }

    pub fn child(&self, local_name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.local_name() == local_name)
    }

    pub fn children_named<'a>(
        &'a self,
        local_name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.local_name() == local_name)
    }

    /// All descendants (depth first, document order) with this local name.
    pub fn descendants_named<'a>(&'a self, local_name: &str, out: &mut Vec<&'a Element>) {
        for c in &self.children {
            if c.local_name() == local_name {
                out.push(c);
            }
            c.descendants_named(local_name, out);
        }
    }
}

/// 1-based line of a byte offset.
pub fn line_of(text: &str, pos: usize) -> usize {
    let pos = pos.min(text.len());
    text.as_bytes()[..pos].iter().filter(|&&b| b == b'\n').count() + 1
}

fn start_element(e: &BytesStart<'_>, text: &str, pos: usize, file: &str) -> Result<Element, Error> {
    let line = line_of(text, pos);
    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| Error::Xml {
            file: file.to_string(),
            line,
            message: format!("bad attribute in <{name}>: {err}"),
        })?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a.unescape_value().map_err(|err| Error::Xml {
            file: file.to_string(),
            line,
            message: format!("bad value of attribute {key} in <{name}>: {err}"),
        })?;
        attrs.push((key, value.into_owned()));
    }
    Ok(Element { name, attrs, children: Vec::new(), line })
}

/// Parses a whole document and returns its root element. `file` names the document in errors.
pub fn parse(text: &str, file: &str) -> Result<Element, Error> {
    // quick-xml skips a byte-order mark and counts positions after it; do the same so that
    // positions index `text`.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    let err_at = |pos: u64, message: String| Error::Xml {
        file: file.to_string(),
        line: line_of(text, pos as usize),
        message,
    };
    loop {
        let before = reader.buffer_position() as usize;
        let ev = reader
            .read_event()
            .map_err(|e| err_at(reader.error_position(), format!("malformed XML: {e}")))?;
        // Skip leading whitespace so the line is the one of the tag itself. Bytes, not str
        // slices: `before` may point inside a multi-byte character (a BOM, for one).
        let bytes = text.as_bytes();
        let mut tag_pos = before.min(bytes.len());
        while tag_pos < bytes.len() && bytes[tag_pos].is_ascii_whitespace() {
            tag_pos += 1;
        }
        match ev {
            Event::Start(e) => {
                let el = start_element(&e, text, tag_pos, file)?;
                if root.is_some() && stack.is_empty() {
                    return Err(err_at(tag_pos as u64, "more than one root element".into()));
                }
                stack.push(el);
            }
            Event::Empty(e) => {
                let el = start_element(&e, text, tag_pos, file)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None if root.is_none() => root = Some(el),
                    None => {
                        return Err(err_at(tag_pos as u64, "more than one root element".into()))
                    }
                }
            }
            Event::End(_) => {
                let el = stack
                    .pop()
                    .ok_or_else(|| err_at(tag_pos as u64, "unexpected end tag".into()))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::Text(t) if stack.is_empty() && !t.iter().all(|b| b.is_ascii_whitespace()) => {
                return Err(err_at(tag_pos as u64, "text outside the root element".into()));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(Error::Xml {
            file: file.to_string(),
            line: open.line,
            message: format!("element <{}> is never closed", open.name),
        });
    }
    root.ok_or_else(|| Error::Xml {
        file: file.to_string(),
        line: 1,
        message: "no root element".into(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tree_attributes_and_lines() {
        let doc = "<?xml version=\"1.0\"?>\n<a:Root x=\"1\">\n  <a:Child name=\"c&amp;d\"/>\n  <b>\n  </b>\n</a:Root>\n";
        let root = parse(doc, "t.xml").unwrap();
        assert_eq!(root.local_name(), "Root");
        assert_eq!(root.line, 2);
        assert_eq!(root.attr("x"), Some("1"));
        assert_eq!(root.children.len(), 2);
        assert_eq!(root.children[0].attr("name"), Some("c&d"));
        assert_eq!(root.children[0].line, 3);
        assert_eq!(root.children[1].line, 4);
    }

    #[test]
    fn byte_order_mark_and_stray_text() {
        // Found by the fuzzer: a BOM followed by a space used to slice inside the BOM.
        assert!(parse("\u{feff} ", "bom.xml").is_err());
        let root = parse("\u{feff}<a x=\"é\">\n<b/></a>", "bom.xml").unwrap();
        assert_eq!(root.children[0].line, 2);
    }

    #[test]
    fn malformed_reports_line() {
        let doc = "<a>\n<b>\n</c>\n</a>\n";
        match parse(doc, "bad.xml") {
            Err(Error::Xml { file, line, message }) => {
                assert_eq!(file, "bad.xml");
                assert_eq!(line, 3, "{message}");
            }
            other => panic!("expected an XML error, got {other:?}"),
        }
        match parse("<a>\n<b x=\"1\">\n", "open.xml") {
            Err(Error::Xml { line, .. }) => assert_eq!(line, 2),
            other => panic!("expected an XML error, got {other:?}"),
        }
    }
}
