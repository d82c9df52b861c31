//! A small element tree over quick-xml, keeping each element's line for error messages.

use quick_xml::events::Event;
use quick_xml::Reader;

/// One XML element: tag, `name` attribute, text content (trimmed), children, 1-based line.
#[derive(Clone, Debug)]
pub struct Element {
    pub tag: String,
    pub name: Option<String>,
    pub text: String,
    pub children: Vec<Element>,
    pub line: usize,
}

impl Element {
    pub fn child(&self, tag: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.tag == tag)
    }
    pub fn children_tagged<'a>(&'a self, tag: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.tag == tag)
    }
    /// The objects of an OpenSim set (`<BodySet><objects>…</objects></BodySet>`).
    pub fn set_objects(&self, set: &str) -> &[Element] {
        self.child(set).and_then(|s| s.child("objects")).map_or(&[], |o| &o.children)
    }
    /// A readable label: `<Tag name="…">` at line n.
    pub fn label(&self) -> String {
        match &self.name {
            Some(n) => format!("<{} name=\"{}\"> (line {})", self.tag, n, self.line),
            None => format!("<{}> (line {})", self.tag, self.line),
        }
    }
}

/// Byte offset → 1-based line number.
fn line_at(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    1 + text.as_bytes()[..end].iter().filter(|b| **b == b'\n').count()
}

/// Parses a whole document; returns the root element or "line N: reason".
pub fn parse(text: &str) -> Result<Element, (usize, String)> {
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(false);
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    // Lines are counted incrementally: the offset only moves forward.
    let mut line = 1usize;
    let mut counted = 0usize;
    let mut line_of = |pos: usize| {
        let pos = pos.min(text.len());
        if pos > counted {
            line += text.as_bytes()[counted..pos].iter().filter(|b| **b == b'\n').count();
            counted = pos;
        }
        line
    };
    loop {
        let start = reader.buffer_position() as usize;
        let ev = match reader.read_event() {
            Ok(ev) => ev,
            Err(e) => {
                let at = reader.error_position() as usize;
                return Err((line_at(text, at), format!("malformed XML: {e}")));
            }
        };
        // The event starts after any whitespace before it.
        let here = start + text[start.min(text.len())..].len()
            - text[start.min(text.len())..].trim_start().len();
        match ev {
            Event::Start(e) | Event::Empty(e) if root.is_some() => {
                return Err((
                    line_of(here),
                    format!(
                        "content after the root element: <{}>",
                        String::from_utf8_lossy(e.name().as_ref())
                    ),
                ));
            }
            Event::Start(e) => {
                let el = element(&e, line_of(here))?;
                stack.push(el);
            }
            Event::Empty(e) => {
                let el = element(&e, line_of(here))?;
                match stack.last_mut() {
                    Some(p) => p.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::End(e) => {
                let Some(el) = stack.pop() else {
                    return Err((line_of(here), "closing tag without an opening tag".into()));
                };
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                if tag != el.tag {
                    return Err((
                        line_of(here),
                        format!(
                            "malformed XML: </{tag}> closes <{}> opened at line {}",
                            el.tag, el.line
                        ),
                    ));
                }
                let mut el = el;
                el.text = el.text.trim().to_string();
                match stack.last_mut() {
                    Some(p) => p.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::Text(t) => {
                if let Some(top) = stack.last_mut() {
                    let s = t.decode().map_err(|e| (line_of(here), format!("bad text: {e}")))?;
                    top.text.push_str(&s);
                }
            }
            Event::CData(t) => {
                if let Some(top) = stack.last_mut() {
                    top.text.push_str(&String::from_utf8_lossy(&t));
                }
            }
            Event::GeneralRef(r) => {
                if let Some(top) = stack.last_mut() {
                    let c = match r.resolve_char_ref() {
                        Ok(Some(c)) => c,
                        _ => match r.as_ref() {
                            b"amp" => '&',
                            b"lt" => '<',
                            b"gt" => '>',
                            b"quot" => '"',
                            b"apos" => '\'',
                            other => {
                                return Err((
                                    line_of(here),
                                    format!("unknown entity &{};", String::from_utf8_lossy(other)),
                                ))
                            }
                        },
                    };
                    top.text.push(c);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err((
            line_at(text, text.len()),
            format!(
                "malformed XML: the file ends inside <{}> opened at line {}",
                open.tag, open.line
            ),
        ));
    }
    root.ok_or((1, "the file has no XML element".into()))
}

fn element(e: &quick_xml::events::BytesStart<'_>, line: usize) -> Result<Element, (usize, String)> {
    let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let name = match e.try_get_attribute("name") {
        Ok(Some(a)) => Some(
            a.unescape_value()
                .map_err(|err| (line, format!("bad name attribute on <{tag}>: {err}")))?
                .into_owned(),
        ),
        Ok(None) => None,
        Err(err) => return Err((line, format!("malformed attributes on <{tag}>: {err}"))),
    };
    Ok(Element { tag, name, text: String::new(), children: Vec::new(), line })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_lines_names_and_text() {
        let doc = "<?xml version=\"1.0\"?>\n<A>\n  <B name=\"x\"> 1 2 &amp; </B>\n  <C/>\n</A>\n";
        let root = parse(doc).unwrap();
        assert_eq!(root.tag, "A");
        let b = root.child("B").unwrap();
        assert_eq!((b.line, b.name.as_deref(), b.text.as_str()), (3, Some("x"), "1 2 &"));
        assert_eq!(root.child("C").unwrap().line, 4);
    }

    #[test]
    fn reports_the_line_of_malformed_xml() {
        let (line, msg) = parse("<A>\n<B>\n</C>\n</A>").unwrap_err();
        assert_eq!(line, 3, "{msg}");
        assert!(msg.contains("</C>"), "{msg}");
        let (line, msg) = parse("<A>\n<B>\n").unwrap_err();
        assert!(msg.contains("ends inside"), "{msg}");
        assert!(line >= 2);
    }
}
