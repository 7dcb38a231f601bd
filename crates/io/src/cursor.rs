//! Byte-level readers shared by the parsers: a whitespace tokenizer for text formats that
//! tracks line numbers, and a bounds-checked binary cursor that tracks byte offsets.
//!
//! Written by hand because every parser must report the line or byte of a fault and check
//! header counts against the bytes left before allocating, which the format crates on
//! crates.io (tobj, ply-rs-bw, stl_io, vtkio, neuroformats) do not do: no byte offsets in errors, no header counts checked against the file size.
use crate::error::{Error, ErrorKind, Location, Result};

/// Whitespace-separated tokens with `#`-comments (optional) and line tracking.
pub(crate) struct Text<'a> {
    s: &'a [u8],
    pos: usize,
    line: usize,
    tok_line: usize,
    comments: bool,
}

impl<'a> Text<'a> {
    pub(crate) fn new(s: &'a [u8], comments: bool) -> Self {
        Text {
            s,
            pos: 0,
            line: 1,
            tok_line: 1,
            comments,
        }
    }
    /// Line of the last token returned (1-based).
    pub(crate) fn last_line(&self) -> usize {
        self.tok_line
    }
    pub(crate) fn loc(&self) -> Location {
        Location::Line(self.tok_line)
    }
    /// Bytes not yet consumed.
    pub(crate) fn remaining(&self) -> usize {
        self.s.len() - self.pos
    }
    pub(crate) fn position(&self) -> usize {
        self.pos
    }
    /// Continues at byte `pos` (after binary data read elsewhere); line numbers stop being
    /// exact after binary data, so callers report byte offsets there.
    pub(crate) fn seek(&mut self, pos: usize) {
        self.pos = pos.min(self.s.len());
    }
    fn skip_space(&mut self) {
        while self.pos < self.s.len() {
            let c = self.s[self.pos];
            if c == b'\n' {
                self.line += 1;
                self.pos += 1;
            } else if c.is_ascii_whitespace() {
                self.pos += 1;
            } else if self.comments && c == b'#' {
                while self.pos < self.s.len() && self.s[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else {
                break;
            }
        }
    }
    /// Next token as bytes.
    pub(crate) fn next_bytes(&mut self) -> Option<&'a [u8]> {
        self.skip_space();
        if self.pos >= self.s.len() {
            self.tok_line = self.line;
            return None;
        }
        let start = self.pos;
        while self.pos < self.s.len() && !self.s[self.pos].is_ascii_whitespace() {
            if self.comments && self.s[self.pos] == b'#' {
                break;
            }
            self.pos += 1;
        }
        self.tok_line = self.line;
        Some(&self.s[start..self.pos])
    }
    /// Next token, or a truncation error naming `what`.
    pub(crate) fn token(&mut self, what: &str) -> Result<&'a str> {
        match self.next_bytes() {
            Some(b) => std::str::from_utf8(b).map_err(|_| {
                Error::syntax(self.loc(), what.to_string(), "bytes that are not text")
            }),
            None => Err(Error::line(
                self.line,
                ErrorKind::Truncated {
                    what: what.to_string(),
                },
            )),
        }
    }
    /// Peeks at the next token without consuming it.
    pub(crate) fn peek(&mut self) -> Option<&'a [u8]> {
        let (p, l, t) = (self.pos, self.line, self.tok_line);
        let r = self.next_bytes();
        self.pos = p;
        self.line = l;
        self.tok_line = t;
        r
    }
    pub(crate) fn f64(&mut self, what: &str) -> Result<f64> {
        let t = self.token(what)?;
        parse_f64(t)
            .ok_or_else(|| Error::syntax(self.loc(), format!("a number ({what})"), quote(t)))
    }
    /// A finite number (coordinates).
    pub(crate) fn finite(&mut self, what: &str) -> Result<f64> {
        let x = self.f64(what)?;
        if !x.is_finite() {
            return Err(Error::line(
                self.tok_line,
                ErrorKind::NonFinite {
                    what: what.to_string(),
                },
            ));
        }
        Ok(x)
    }
    pub(crate) fn point(&mut self, what: &str) -> Result<[f64; 3]> {
        Ok([self.finite(what)?, self.finite(what)?, self.finite(what)?])
    }
    pub(crate) fn int(&mut self, what: &str) -> Result<i64> {
        let t = self.token(what)?;
        t.parse::<i64>()
            .map_err(|_| Error::syntax(self.loc(), format!("an integer ({what})"), quote(t)))
    }
    pub(crate) fn count(&mut self, what: &str) -> Result<usize> {
        let t = self.token(what)?;
        t.parse::<usize>().map_err(|_| {
            Error::syntax(
                self.loc(),
                format!("a non-negative count ({what})"),
                quote(t),
            )
        })
    }
    /// Checks that `count` records of at least `min_tokens` tokens each fit in the bytes left
    /// (a token and its separator take at least two bytes).
    pub(crate) fn check_count(&self, count: usize, min_tokens: usize, what: &str) -> Result<()> {
        let max = (self.remaining() as u64 + 1) / (2 * min_tokens.max(1) as u64);
        if count as u64 > max {
            return Err(Error::line(
                self.tok_line,
                ErrorKind::CountTooLarge {
                    what: what.to_string(),
                    count: count as u64,
                    max,
                },
            ));
        }
        Ok(())
    }
    /// Skips to the start of the next line.
    pub(crate) fn skip_line(&mut self) {
        while self.pos < self.s.len() && self.s[self.pos] != b'\n' {
            self.pos += 1;
        }
        if self.pos < self.s.len() {
            self.pos += 1;
            self.line += 1;
        }
    }
    /// The tokens left on the current line (after the last token read).
    pub(crate) fn rest_of_line(&mut self) -> &'a [u8] {
        let start = self.pos;
        while self.pos < self.s.len() && self.s[self.pos] != b'\n' {
            self.pos += 1;
        }
        let r = &self.s[start..self.pos];
        if self.pos < self.s.len() {
            self.pos += 1;
            self.line += 1;
        }
        r
    }
}

/// Parses a float, accepting what C's strtod accepts for finite values plus nan/inf.
pub(crate) fn parse_f64(t: &str) -> Option<f64> {
    t.parse::<f64>().ok().or_else(|| {
        // Fortran-style exponents (1.0D+02) appear in some exporters.
        if t.contains(['d', 'D']) {
            t.replace(['d', 'D'], "e").parse().ok()
        } else {
            None
        }
    })
}

/// Quotes a token for an error message, shortened.
pub(crate) fn quote(t: &str) -> String {
    let mut s: String = t.chars().take(40).collect();
    if t.chars().count() > 40 {
        s.push_str("...");
    }
    format!("\"{s}\"")
}

/// A bounds-checked binary cursor; offsets in errors are relative to the start of `b` plus
/// `base`.
pub(crate) struct Bytes<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub(crate) fn new(b: &'a [u8]) -> Self {
        Bytes { b, pos: 0 }
    }
    pub(crate) fn at(b: &'a [u8], pos: usize) -> Self {
        Bytes { b, pos }
    }
    pub(crate) fn pos(&self) -> usize {
        self.pos
    }
    pub(crate) fn remaining(&self) -> usize {
        self.b.len().saturating_sub(self.pos)
    }
    pub(crate) fn loc(&self) -> Location {
        Location::Byte(self.pos as u64)
    }
    pub(crate) fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8]> {
        if self.remaining() < n {
            return Err(Error::byte(
                self.pos as u64,
                ErrorKind::Truncated {
                    what: what.to_string(),
                },
            ));
        }
        let r = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(r)
    }
    /// Checks that `count` records of `size` bytes fit in what is left.
    pub(crate) fn check_count(&self, count: u64, size: u64, what: &str) -> Result<()> {
        let max = self.remaining() as u64 / size.max(1);
        if count > max {
            return Err(Error::byte(
                self.pos as u64,
                ErrorKind::CountTooLarge {
                    what: what.to_string(),
                    count,
                    max,
                },
            ));
        }
        Ok(())
    }
    pub(crate) fn u8(&mut self, what: &str) -> Result<u8> {
        Ok(self.take(1, what)?[0])
    }
    pub(crate) fn arr<const N: usize>(&mut self, what: &str) -> Result<[u8; N]> {
        let s = self.take(N, what)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }
}

/// Byte order of binary data.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Endian {
    Little,
    Big,
}

macro_rules! rd {
    ($name:ident, $t:ty, $n:expr) => {
        pub(crate) fn $name(c: &mut Bytes<'_>, e: Endian, what: &str) -> Result<$t> {
            let a = c.arr::<$n>(what)?;
            Ok(match e {
                Endian::Little => <$t>::from_le_bytes(a),
                Endian::Big => <$t>::from_be_bytes(a),
            })
        }
    };
}
rd!(read_u16, u16, 2);
rd!(read_i16, i16, 2);
rd!(read_u32, u32, 4);
rd!(read_i32, i32, 4);
rd!(read_u64, u64, 8);
rd!(read_i64, i64, 8);
rd!(read_f32, f32, 4);
rd!(read_f64, f64, 8);

/// Converts an index read from a file to `u32`, checking its range.
pub(crate) fn to_index(
    i: i64,
    n_vertices: usize,
    what: impl FnOnce() -> String,
    loc: Location,
) -> Result<u32> {
    if i < 0 || i as u64 >= n_vertices as u64 {
        return Err(Error::at(
            ErrorKind::IndexOutOfRange {
                what: what(),
                index: i,
                n_vertices,
            },
            loc,
        ));
    }
    Ok(i as u32)
}
