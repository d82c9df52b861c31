//! The event loop that builds the tree (or only checks the document).

use std::borrow::Cow;

use quick_xml::events::attributes::{AttrError, Attributes};
use quick_xml::events::{BytesDecl, BytesRef, BytesStart, Event};
use quick_xml::Reader;

use crate::cursor::Cursor;
use crate::doc::{Document, Entry};
use crate::{Element, Error, ErrorKind, Limits};

/// Parses a whole document with the default [`Limits`] and returns its root element. `file`
/// names the document in errors.
pub fn parse(text: &str, file: &str) -> Result<Element, Error> {
    parse_with(text, file, &Limits::default())
}

/// [`parse`] with explicit limits.
pub fn parse_with(text: &str, file: &str, limits: &Limits) -> Result<Element, Error> {
    Ok(Document::parse(text, file, limits)?.root().to_element())
}

/// Checks that a document is well formed and within `limits` without keeping a tree (only the
/// chain of open elements is held).
pub fn check(text: &str, file: &str, limits: &Limits) -> Result<(), Error> {
    Builder::new(text, file, limits, false)?.run().map(drop)
}

/// [`parse_with`] on raw bytes: a UTF-8 byte-order mark is skipped, a UTF-16 one or bytes that
/// are not UTF-8 are an [`ErrorKind::Encoding`] error at their line.
pub fn parse_bytes(bytes: &[u8], file: &str, limits: &Limits) -> Result<Element, Error> {
    Ok(Document::parse_bytes(bytes, file, limits)?.root().to_element())
}

impl<'t> Document<'t> {
    /// Reads a whole document within `limits`, borrowing from `text` (`file` names it in
    /// errors). The same checks and errors as [`parse_with`], which builds its tree from this.
    pub fn parse(text: &'t str, file: &str, limits: &Limits) -> Result<Document<'t>, Error> {
        Builder::new(text, file, limits, true)?.run()
    }

    /// [`Document::parse`] on raw bytes, checked as [`parse_bytes`] checks them.
    pub fn parse_bytes(
        bytes: &'t [u8],
        file: &str,
        limits: &Limits,
    ) -> Result<Document<'t>, Error> {
        Document::parse(utf8_text(bytes, file, limits)?, file, limits)
    }
}

/// The text of a document's bytes: a UTF-8 byte-order mark is skipped; a UTF-16 one, a
/// document over the size limit or bytes that are not UTF-8 are errors.
fn utf8_text<'b>(bytes: &'b [u8], file: &str, limits: &Limits) -> Result<&'b str, Error> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    if bytes.starts_with(b"\xFF\xFE") || bytes.starts_with(b"\xFE\xFF") {
        let message = "the file is UTF-16 (byte-order mark); only UTF-8 is read".to_string();
        return Err(Error {
            file: file.into(),
            line: 1,
            column: 1,
            kind: ErrorKind::Encoding,
            message,
        });
    }
    if bytes.len() > limits.max_bytes {
        return Err(too_large(file, bytes.len(), limits));
    }
    std::str::from_utf8(bytes).map_err(|e| {
        let (line, column) = Cursor::new(bytes).at(e.valid_up_to());
        let message = format!("invalid UTF-8 (byte {})", e.valid_up_to());
        Error { file: file.into(), line, column, kind: ErrorKind::Encoding, message }
    })
}

fn too_large(file: &str, len: usize, limits: &Limits) -> Error {
    Error {
        file: file.into(),
        line: 1,
        column: 1,
        kind: ErrorKind::TooLarge,
        message: format!(
            "the document is {len} bytes, more than the limit of {} bytes",
            limits.max_bytes
        ),
    }
}

/// The document under construction and the reader's state.
struct Builder<'t, 'f> {
    text: &'t str,
    file: &'f str,
    limits: Limits,
    /// Whether to keep attributes, text and finished elements (false: only check; then the
    /// document holds only the chain of open elements).
    keep: bool,
    cursor: Cursor<'t>,
    doc: Document<'t>,
    /// The indices of the open elements, outermost first.
    open: Vec<usize>,
    /// Whether the root element has been closed.
    done: bool,
    /// The attribute names of the start tag being read, with their offsets in the tag.
    keys: Vec<(usize, &'t str)>,
}

impl<'t, 'f> Builder<'t, 'f> {
    fn new(text: &'t str, file: &'f str, limits: &Limits, keep: bool) -> Result<Self, Error> {
        // Positions then index the text after the mark, as quick-xml's do.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.len() > limits.max_bytes {
            return Err(too_large(file, text.len(), limits));
        }
        let cursor = Cursor::new(text.as_bytes());
        let mut doc = Document::default();
        if keep {
            // About what the documents read here hold (an SSD has an element per 54 bytes), so
            // that the table seldom grows; the attributes' table grows (reserving it too cost
            // more in the allocator than it saved).
            doc.nodes.reserve(text.len() / 64);
        }
        let (open, done, keys) = (Vec::new(), false, Vec::new());
        Ok(Builder { text, file, limits: *limits, keep, cursor, doc, open, done, keys })
    }

    fn run(mut self) -> Result<Document<'t>, Error> {
        let mut reader = Reader::from_str(self.text);
        reader.config_mut().check_end_names = true;
        loop {
            // Whitespace is reported as text, so an element's event starts at its `<`.
            let before = reader.buffer_position() as usize;
            match reader.read_event() {
                Ok(Event::Eof) => break,
                Ok(event) => self.event(event, before)?,
                Err(e) => return Err(self.malformed(&reader, e)),
            }
        }
        self.finish()
    }

    fn error(&mut self, pos: usize, kind: ErrorKind, message: String) -> Error {
        let (line, column) = self.cursor.at(pos);
        Error { file: self.file.to_string(), line, column, kind, message }
    }

    fn syntax(&mut self, pos: usize, message: impl std::fmt::Display) -> Error {
        self.error(pos, ErrorKind::Syntax, format!("malformed XML: {message}"))
    }

    fn malformed(&mut self, reader: &Reader<&[u8]>, e: quick_xml::Error) -> Error {
        let pos = reader.error_position() as usize;
        let opened = match (&e, self.open.last()) {
            (
                quick_xml::Error::IllFormed(quick_xml::errors::IllFormedError::MismatchedEndTag {
                    ..
                }),
                Some(&open),
            ) => {
                let open = &self.doc.nodes[open];
                format!(" (<{}> opened at line {})", open.name, open.line)
            }
            _ => String::new(),
        };
        self.syntax(pos, format!("{e}{opened}"))
    }

    fn event(&mut self, event: Event<'t>, at: usize) -> Result<(), Error> {
        match event {
            Event::Start(e) => {
                let i = self.start(&e, at)?;
                self.open.push(i);
            }
            Event::Empty(e) => {
                let i = self.start(&e, at)?;
                self.close(i);
            }
            Event::End(_) => {
                let Some(i) = self.open.pop() else {
                    return Err(self.syntax(at, "closing tag without an opening tag"));
                };
                self.close(i);
            }
            Event::Text(t) => {
                // The indentation between elements (most of the text events) is dropped as
                // `text` would drop it, without decoding it first.
                if self.top_text_empty() && is_blank(&t) {
                    return Ok(());
                }
                let s = t.decode().map_err(|e| self.syntax(at, format!("bad text: {e}")))?;
                self.text(s, at)?;
            }
            Event::CData(t) => {
                let s = t.decode().map_err(|e| self.syntax(at, format!("bad CDATA: {e}")))?;
                self.text(s, at)?;
            }
            Event::GeneralRef(r) => {
                let c = self.entity(&r, at)?;
                self.text(Cow::Owned(c.to_string()), at)?;
            }
            Event::Decl(d) => self.declaration(&d, at)?,
            Event::Comment(_) | Event::PI(_) | Event::DocType(_) | Event::Eof => {}
        }
        Ok(())
    }

    /// Whether the innermost open element has no text kept yet (or there is none open).
    fn top_text_empty(&self) -> bool {
        self.open.last().is_none_or(|&i| !self.keep || self.doc.nodes[i].text.is_empty())
    }

    /// A new element from its start tag, checked against the depth limit; its index.
    fn start(&mut self, e: &BytesStart<'t>, at: usize) -> Result<usize, Error> {
        // The tag's text as the document has it, between `<` and `>` (or `/>`), so that the
        // names and values borrowed from it live as long as the document.
        let Some(tag) = self.text.get(at + 1..at + 1 + e.len()) else {
            return Err(self.syntax(at, "a start tag the reader could not place"));
        };
        debug_assert_eq!(tag.as_ptr(), e.as_ptr(), "the tag is placed where the reader read it");
        let name = tag.get(..e.name().as_ref().len()).unwrap_or(tag);
        if self.done {
            return Err(self.syntax(at, format!("content after the root element: <{name}>")));
        }
        let depth = self.open.len() + 1;
        if depth > self.limits.max_depth {
            let message = format!(
                "<{name}> is nested {depth} elements deep, more than the limit of {}",
                self.limits.max_depth
            );
            return Err(self.error(at, ErrorKind::TooDeep, message));
        }
        let (line, column) = self.cursor.at(at);
        let first_attr = self.doc.attrs.len();
        self.attributes(tag, name, at)?;
        let end_attr = self.doc.attrs.len();
        let text = Cow::Borrowed("");
        let i = self.doc.nodes.len();
        let entry = Entry { name, first_attr, end_attr, text, end: i + 1, line, column };
        self.doc.nodes.push(entry);
        Ok(i)
    }

    /// Checks the attributes of a start tag (`tag`, from its name on) and, when keeping the
    /// tree, appends them to the document's table.
    fn attributes(&mut self, tag: &'t str, name: &str, at: usize) -> Result<(), Error> {
        let mut attributes = Attributes::new(tag, name.len());
        // Duplicates are found here, in a list kept from tag to tag, not in one the iterator
        // would allocate for every tag.
        attributes.with_checks(false);
        self.keys.clear();
        for a in attributes {
            let a =
                a.map_err(|err| self.syntax(at, format!("bad attribute in <{name}>: {err}")))?;
            let key = within(tag, a.key.0).unwrap_or("?");
            let start = key.as_ptr() as usize - tag.as_ptr() as usize;
            if let Some(&(earlier, _)) = self.keys.iter().find(|(_, k)| *k == key) {
                let err = AttrError::Duplicated(start, earlier);
                return Err(self.syntax(at, format!("bad attribute in <{name}>: {err}")));
            }
            self.keys.push((start, key));
            let value = match within(tag, &a.value) {
                // Without a reference there is nothing to unescape: the text is the value.
                Some(raw) if !raw.contains('&') => Ok(Cow::Borrowed(raw)),
                _ => a.unescape_value(),
            }
            .map_err(|err| {
                self.syntax(at, format!("bad value of attribute {key} in <{name}>: {err}"))
            })?;
            if self.keep {
                self.doc.attrs.push((key, value));
            }
        }
        Ok(())
    }

    /// Closes element `i`: its text trimmed, its subtree's end noted; when only checking, it
    /// is forgotten (its descendants already were).
    fn close(&mut self, i: usize) {
        let end = self.doc.nodes.len();
        let entry = &mut self.doc.nodes[i];
        entry.end = end;
        match &mut entry.text {
            Cow::Borrowed(s) => *s = s.trim(),
            Cow::Owned(s) => trim_in_place(s),
        }
        if !self.keep {
            self.doc.nodes.truncate(i);
        }
        self.done = self.open.is_empty();
    }

    fn text(&mut self, s: Cow<'t, str>, at: usize) -> Result<(), Error> {
        match self.open.last() {
            Some(&i) if self.keep => {
                let text = &mut self.doc.nodes[i].text;
                // Leading whitespace would be trimmed anyway: not storing it keeps the
                // indentation between elements out of memory.
                if text.is_empty() {
                    if !is_blank(s.as_bytes()) {
                        *text = s;
                    }
                } else {
                    text.to_mut().push_str(&s);
                }
            }
            Some(_) => {}
            None if is_blank(s.as_bytes()) => {}
            None => {
                let at = at + (s.len() - s.trim_start().len());
                return Err(self.syntax(at, "text outside the root element"));
            }
        }
        Ok(())
    }

    fn entity(&mut self, r: &BytesRef<'_>, at: usize) -> Result<char, Error> {
        if let Ok(Some(c)) = r.resolve_char_ref() {
            return Ok(c);
        }
        Ok(match r.as_ref() {
            b"amp" => '&',
            b"lt" => '<',
            b"gt" => '>',
            b"quot" => '"',
            b"apos" => '\'',
            other => {
                let name = String::from_utf8_lossy(other).into_owned();
                return Err(self.syntax(at, format!("unknown entity &{name};")));
            }
        })
    }

    /// The XML declaration: before the root, and in an encoding the text can be in.
    fn declaration(&mut self, d: &BytesDecl<'_>, at: usize) -> Result<(), Error> {
        if self.done || !self.open.is_empty() {
            return Err(self.syntax(at, "the XML declaration must come before the root element"));
        }
        let encoding = match d.encoding() {
            None => return Ok(()),
            Some(Ok(enc)) => String::from_utf8_lossy(&enc).to_ascii_lowercase(),
            Some(Err(e)) => return Err(self.syntax(at, format!("bad XML declaration: {e}"))),
        };
        let wide = ["utf-16", "utf16", "utf-32", "utf32", "ucs-2", "ucs-4", "ucs2", "ucs4"];
        if wide.iter().any(|w| encoding.starts_with(w)) {
            let message =
                format!("the XML declaration says encoding=\"{encoding}\"; only UTF-8 is read");
            return Err(self.error(at, ErrorKind::Encoding, message));
        }
        Ok(())
    }

    fn finish(self) -> Result<Document<'t>, Error> {
        if let Some(&open) = self.open.last() {
            let open = &self.doc.nodes[open];
            let message =
                format!("malformed XML: <{}> is never closed (the file ends inside it)", open.name);
            return Err(Error {
                file: self.file.into(),
                line: open.line,
                column: open.column,
                kind: ErrorKind::Syntax,
                message,
            });
        }
        if !self.done {
            return Err(Error {
                file: self.file.into(),
                line: 1,
                column: 1,
                kind: ErrorKind::Syntax,
                message: "malformed XML: no root element".into(),
            });
        }
        Ok(self.doc)
    }
}

/// `inner`, a part of `outer`, as the text it is in `outer` (`None` if it is not a part of it).
fn within<'t>(outer: &'t str, inner: &[u8]) -> Option<&'t str> {
    let offset = (inner.as_ptr() as usize).checked_sub(outer.as_ptr() as usize)?;
    outer.get(offset..offset.checked_add(inner.len())?)
}

fn is_blank(s: &[u8]) -> bool {
    s.iter().all(|b| b.is_ascii_whitespace())
}

fn trim_in_place(s: &mut String) {
    let end = s.trim_end().len();
    s.truncate(end);
    let start = s.len() - s.trim_start().len();
    s.drain(..start);
}
