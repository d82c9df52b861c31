//! Parse errors, with the line of the fault where the XML itself is broken.

use quick_xml::events::Event;
use quick_xml::Reader;

/// Why a model description could not be read, parsed or rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The file could not be read.
    #[error("{path}: {message}")]
    Io {
        /// The file, as given.
        path: String,
        /// Why, as the I/O error puts it (missing file, no permission, not UTF-8, ...).
        message: String,
    },
    /// The document is not well-formed XML (or nests too deep), at `line`.
    #[error("{}line {line}: malformed XML: {message}", file.as_deref().map(|f| format!("{f}: ")).unwrap_or_default())]
    Xml {
        /// The file the document came from, once known ([`Error::in_file`]).
        file: Option<String>,
        /// 1-based line of the fault.
        line: usize,
        /// The XML reader's description of the fault.
        message: String,
    },
    /// The document is well-formed XML but not a valid FMI 2.0 model description (a
    /// missing or mistyped attribute, a variable without a type, a duplicate name, a
    /// ModelStructure index out of range), or it could not be rendered.
    #[error("not a valid FMI 2.0 model description: {message}")]
    Schema {
        /// What is wrong, naming the element or attribute.
        message: String,
    },
    /// [`Error::Schema`] for a document read from `file`.
    #[error("{file}: not a valid FMI 2.0 model description: {message}")]
    SchemaInFile {
        /// The file the document came from.
        file: String,
        /// What is wrong, naming the element or attribute.
        message: String,
    },
}

impl Error {
    /// Attaches the file the document came from.
    pub fn in_file(self, path: &std::path::Path) -> Self {
        let file = path.display().to_string();
        match self {
            Error::Xml { line, message, .. } => Error::Xml { file: Some(file), line, message },
            Error::Schema { message } => Error::SchemaInFile { file, message },
            other => other,
        }
    }

    /// The line of a malformed-XML error.
    pub fn line(&self) -> Option<usize> {
        match self {
            Error::Xml { line, .. } => Some(*line),
            _ => None,
        }
    }
}

/// 1-based line of a byte offset.
pub fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end].iter().filter(|b| **b == b'\n').count() + 1
}

/// Reads the whole document event by event so that a syntax error is reported with the line
/// where it happens, and refuses elements nested deeper than `xml_tree::DEFAULT_MAX_DEPTH`;
/// the serde pass that follows only reports shape errors.
pub fn check_well_formed(xml: &str) -> Result<(), Error> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut depth = 0usize;
    let mut saw_root = false;
    loop {
        let pos = reader.buffer_position() as usize;
        match reader.read_event() {
            Ok(Event::Eof) => break,
            Ok(Event::Start(_)) => {
                depth += 1;
                saw_root = true;
                // The serde pass recurses per level: refuse what could exhaust the stack.
                if depth > xml_tree::DEFAULT_MAX_DEPTH {
                    return Err(Error::Xml {
                        file: None,
                        line: line_of(xml, pos),
                        message: format!(
                            "elements nest more than {} deep",
                            xml_tree::DEFAULT_MAX_DEPTH
                        ),
                    });
                }
            }
            Ok(Event::Empty(_)) => saw_root = true,
            Ok(Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(_) => {}
            Err(e) => {
                let at = (reader.error_position() as usize).max(pos);
                return Err(Error::Xml {
                    file: None,
                    line: line_of(xml, at),
                    message: e.to_string(),
                });
            }
        }
    }
    if !saw_root {
        return Err(Error::Xml { file: None, line: 1, message: "no root element".into() });
    }
    if depth != 0 {
        return Err(Error::Xml {
            file: None,
            line: line_of(xml, xml.len()),
            message: "document ends inside an open element".into(),
        });
    }
    Ok(())
}
