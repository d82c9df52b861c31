//! Byte offset → line and column, counted incrementally.

/// Converts byte offsets of one text to 1-based (line, column). Offsets asked in increasing
/// order cost the bytes between them (newlines found with `memchr`'s vector search), so a
/// whole document costs one pass; an earlier offset
/// (only ever asked for an error) restarts the count from the beginning.
pub(crate) struct Cursor<'t> {
    bytes: &'t [u8],
    at: usize,
    line: usize,
    column: usize,
}

impl<'t> Cursor<'t> {
    pub(crate) fn new(bytes: &'t [u8]) -> Self {
        Cursor { bytes, at: 0, line: 1, column: 1 }
    }

    /// Line and column (in characters) of byte offset `pos` (clamped to the text).
    pub(crate) fn at(&mut self, pos: usize) -> (usize, usize) {
        let pos = pos.min(self.bytes.len());
        if pos < self.at {
            *self = Cursor::new(self.bytes);
        }
        let chunk = &self.bytes[self.at..pos];
        let since_newline = match memchr::memrchr(b'\n', chunk) {
            Some(last) => {
                self.line += count(&chunk[..=last], |b| b == b'\n');
                self.column = 1;
                &chunk[last + 1..]
            }
            None => chunk,
        };
        self.column += characters(since_newline);
        self.at = pos;
        (self.line, self.column)
    }
}

/// How many characters the UTF-8 text `bytes` holds: its length when it is ASCII (checked a
/// word at a time), else the bytes that are not continuation bytes.
fn characters(bytes: &[u8]) -> usize {
    if bytes.is_ascii() {
        return bytes.len();
    }
    count(bytes, |b| b & 0xC0 != 0x80)
}

/// How many bytes satisfy `pred`, counted in blocks of 255 with byte-wide counters (which the
/// compiler vectorizes).
fn count(bytes: &[u8], pred: impl Fn(u8) -> bool) -> usize {
    let block = |c: &[u8]| c.iter().fold(0u8, |n, &b| n + u8::from(pred(b))) as usize;
    bytes.chunks(255).map(block).sum()
}
