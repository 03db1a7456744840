//! The JSON layout of proof files: pretty-printed, except that arrays of strings and numbers
//! (points, intervals, index lists) stay on one line, so a file is readable and a quarter of the size.

use serde_json::ser::Formatter;
use std::io::{self, Write};

enum Frame {
    /// `inline` is decided by the first element; `pending` holds `first` until the element
    /// starts and shows whether it is a scalar.
    Array {
        inline: Option<bool>,
        pending: Option<bool>,
    },
    Object {
        has_value: bool,
    },
}

/// Pretty JSON with two-space indentation and one-line arrays of scalars.
#[derive(Default)]
pub struct ProofFormatter {
    stack: Vec<Frame>,
}

fn indent<W: ?Sized + Write>(w: &mut W, depth: usize) -> io::Result<()> {
    w.write_all(b"\n")?;
    for _ in 0..depth {
        w.write_all(b"  ")?;
    }
    Ok(())
}

impl ProofFormatter {
    /// Writes the separator before an array element once its kind is known.
    fn flush<W: ?Sized + Write>(&mut self, w: &mut W, scalar: bool) -> io::Result<()> {
        let depth = self.stack.len();
        if let Some(Frame::Array { inline, pending }) = self.stack.last_mut() {
            if let Some(first) = pending.take() {
                let one_line = *inline.get_or_insert(scalar);
                if one_line {
                    if !first {
                        w.write_all(b", ")?;
                    }
                } else {
                    if !first {
                        w.write_all(b",")?;
                    }
                    indent(w, depth)?;
                }
            }
        }
        Ok(())
    }
}

macro_rules! integer {
    ($($name:ident: $t:ty),*) => {$(
        fn $name<W: ?Sized + Write>(&mut self, w: &mut W, value: $t) -> io::Result<()> {
            self.flush(w, true)?;
            write!(w, "{value}")
        }
    )*};
}

impl Formatter for ProofFormatter {
    integer!(write_i8: i8, write_i16: i16, write_i32: i32, write_i64: i64,
             write_u8: u8, write_u16: u16, write_u32: u32, write_u64: u64);

    fn write_null<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.flush(w, false)?;
        w.write_all(b"null")
    }

    fn write_bool<W: ?Sized + Write>(&mut self, w: &mut W, value: bool) -> io::Result<()> {
        self.flush(w, false)?;
        w.write_all(if value { b"true" } else { b"false" })
    }

    fn begin_string<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.flush(w, true)?;
        w.write_all(b"\"")
    }

    fn begin_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.flush(w, false)?;
        self.stack.push(Frame::Array {
            inline: None,
            pending: None,
        });
        w.write_all(b"[")
    }

    fn begin_array_value<W: ?Sized + Write>(&mut self, _w: &mut W, first: bool) -> io::Result<()> {
        if let Some(Frame::Array { pending, .. }) = self.stack.last_mut() {
            *pending = Some(first);
        }
        Ok(())
    }

    fn end_array_value<W: ?Sized + Write>(&mut self, _w: &mut W) -> io::Result<()> {
        Ok(())
    }

    fn end_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        if let Some(Frame::Array {
            inline: Some(false),
            ..
        }) = self.stack.pop()
        {
            indent(w, self.stack.len())?;
        }
        w.write_all(b"]")
    }

    fn begin_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.flush(w, false)?;
        self.stack.push(Frame::Object { has_value: false });
        w.write_all(b"{")
    }

    fn begin_object_key<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        if let Some(Frame::Object { has_value }) = self.stack.last_mut() {
            *has_value = true;
        }
        if !first {
            w.write_all(b",")?;
        }
        indent(w, self.stack.len())
    }

    fn begin_object_value<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        w.write_all(b": ")
    }

    fn end_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        if let Some(Frame::Object { has_value: true }) = self.stack.pop() {
            indent(w, self.stack.len())?;
        }
        w.write_all(b"}")
    }
}

/// Serialises `value` in the proof layout.
pub fn to_vec<T: serde::Serialize>(value: &T) -> serde_json::Result<Vec<u8>> {
    let mut out = Vec::new();
    let mut serializer =
        serde_json::Serializer::with_formatter(&mut out, ProofFormatter::default());
    value.serialize(&mut serializer)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn string_arrays_stay_on_one_line() {
        let value = serde_json::json!({"p": ["1", "-3/7"], "q": [["1"], {"a": [1, 2]}], "e": {}});
        let text = String::from_utf8(super::to_vec(&value).unwrap()).unwrap();
        let expected = "{\n  \"e\": {},\n  \"p\": [\"1\", \"-3/7\"],\n  \"q\": [\n    [\"1\"],\n    {\n      \"a\": [1, 2]\n    }\n  ]\n}";
        assert_eq!(text, expected);
        let back: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, value);
    }
}
