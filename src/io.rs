//! Reading the files a user names: regular files only, at most a documented number of
//! bytes, read incrementally. A path may name `/dev/zero` (an endless stream), a FIFO (whose
//! opening blocks until a writer comes) or a directory: each is refused with an error
//! naming the path, before anything is read.
//!
//! The path's metadata is checked first (`stat` does not block on a FIFO); the file is then
//! opened non-blocking (a FIFO swapped in after the check cannot hang the open) and its
//! handle checked again; at most `cap + 1` bytes are read, so a file that grows past the cap
//! while it is read is refused too. The caps are listed in docs/FORMATS.md.
//!
//! It also holds how names are printed ([`printable`]): a path or a string a user gave, or
//! that a file holds, reaches a terminal or a report only with its control and other
//! non-printing characters escaped, so that it cannot forge a line (a newline in an object
//! path followed by `mu = 2`) or send an escape sequence.

use std::borrow::Cow;
use std::fmt;
use std::fmt::Write as _;
use std::fs::{File, Metadata};
use std::io::Read;
use std::path::{Path, PathBuf};

/// Mesh files (OFF, OBJ, PLY, STL): 32 MiB (a binary STL of 670,000 triangles; `faces`
/// needs about 16 bytes of memory per byte of such a file).
pub const MESH_CAP: u64 = 32 << 20;
/// Proof files: 64 MiB.
pub const PROOF_CAP: u64 = 64 << 20;
/// JSON inputs (contact, claims and certificate files, plan records, manifests and
/// results): 64 MiB.
pub const JSON_CAP: u64 = 64 << 20;
/// cdd `.ine` files: 64 MiB.
pub const INE_CAP: u64 = 64 << 20;

/// Why a file was not read.
#[derive(Debug)]
pub enum ReadErrorKind {
    /// The operating system's error (no such file, permission denied, ...).
    Io(std::io::Error),
    /// Not a regular file: a directory, a FIFO, a device or a socket.
    NotRegular(&'static str),
    /// Larger than the cap: `size` is the file's length, or `None` when the length was
    /// within the cap but more bytes could be read (a file growing, or a special file that
    /// reports no length).
    TooLarge { size: Option<u64>, cap: u64 },
    /// The bytes are not UTF-8 text (`line` is the 1-based line of the first bad byte).
    NotUtf8 { line: usize },
}

/// A file that could not be read, with its path.
#[derive(Debug)]
pub struct ReadError {
    pub path: PathBuf,
    pub kind: ReadErrorKind,
}

impl fmt::Display for ReadErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadErrorKind::Io(error) => write!(f, "cannot read: {error}"),
            ReadErrorKind::NotRegular(what) => {
                write!(f, "cannot read: {what}, not a regular file")
            }
            ReadErrorKind::TooLarge { size, cap } => {
                let size = size.map_or_else(|| "more".to_string(), |s| s.to_string());
                write!(
                    f,
                    "cannot read: the file has {size} bytes, more than the limit of {cap} bytes \
                     ({} MiB)",
                    cap >> 20
                )
            }
            ReadErrorKind::NotUtf8 { line } => write!(f, "line {line}: not UTF-8 text"),
        }
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", shown(&self.path), self.kind)
    }
}

/// Whether `c` is escaped when printed: a control character (C0, DEL, C1), a line or
/// paragraph separator, or an invisible format character (soft hyphen, zero-width
/// characters, bidirectional embeddings, overrides and isolates, the byte-order mark,
/// interlinear annotations, tags).
pub fn non_printing(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{ad}'
                | '\u{600}'..='\u{605}'
                | '\u{61c}'
                | '\u{6dd}'
                | '\u{70f}'
                | '\u{180e}'
                | '\u{200b}'..='\u{200f}'
                | '\u{2028}'..='\u{202e}'
                | '\u{2060}'..='\u{206f}'
                | '\u{feff}'
                | '\u{fff9}'..='\u{fffb}'
                | '\u{110bd}'
                | '\u{1d173}'..='\u{1d17a}'
                | '\u{e0001}'
                | '\u{e0020}'..='\u{e007f}'
        )
}

/// `text` as it is printed: every [`non_printing`] character escaped, `\n`, `\r`, `\t`,
/// `\xNN` for the other ASCII ones (`\x1b` for ESC), `\u{NNNN}` above. Every path, name and
/// string that comes from a user or a file goes through this function before it is printed
/// (in a message, a table, a report or an error), so it stays on its line and sends no
/// escape sequence. Backslashes are kept as they are, so escaping twice changes nothing.
pub fn printable(text: &str) -> Cow<'_, str> {
    if !text.chars().any(non_printing) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        match c {
            c if !non_printing(c) => out.push(c),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if c.is_ascii() => {
                let _ = write!(out, "\\x{:02x}", u32::from(c));
            }
            c => {
                let _ = write!(out, "\\u{{{:x}}}", u32::from(c));
            }
        }
    }
    Cow::Owned(out)
}

/// JSON text as it is printed: every [`non_printing`] character other than the line breaks
/// of the layout escaped as `\uXXXX` (a UTF-16 pair above U+FFFF). serde_json escapes only
/// C0 controls; DEL, C1 controls and bidirectional overrides would otherwise reach the
/// terminal raw. Such characters can only be inside strings (the layout is spaces and
/// newlines, and a newline in a string is already `\n`), so the JSON means the same.
pub fn printable_json(text: &str) -> Cow<'_, str> {
    if !text.chars().any(|c| c != '\n' && non_printing(c)) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if c != '\n' && non_printing(c) {
            let mut units = [0u16; 2];
            for unit in c.encode_utf16(&mut units) {
                let _ = write!(out, "\\u{unit:04x}");
            }
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// A path as it is printed: [`printable`] of its text (bytes that are not UTF-8 shown as
/// U+FFFD).
pub fn shown(path: &Path) -> String {
    printable(&path.to_string_lossy()).into_owned()
}

/// Several lines as they are printed: each line [`printable`], the line breaks kept (for
/// output assembled from lines whose names are already escaped, as a last guard).
pub fn printable_lines(text: &str) -> String {
    text.split('\n')
        .map(printable)
        .collect::<Vec<_>>()
        .join("\n")
}

impl std::error::Error for ReadError {}

/// What kind of file `metadata` describes, if it is not a regular file.
fn not_regular(metadata: &Metadata) -> Option<&'static str> {
    let kind = metadata.file_type();
    if kind.is_file() {
        return None;
    }
    if kind.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if kind.is_char_device() || kind.is_block_device() {
            return Some("a device");
        }
        if kind.is_socket() {
            return Some("a socket");
        }
    }
    Some("a special file")
}

/// Opens `path` for reading without blocking (a FIFO opened for reading waits for a writer;
/// a regular file ignores the flag).
fn open_nonblocking(path: &Path) -> std::io::Result<File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// Checks that `path` is a regular file (for a file that is opened by a library, such as a
/// database, rather than read here), without opening it.
pub fn check_regular(path: &Path) -> Result<(), ReadError> {
    let fail = |kind| ReadError {
        path: path.to_path_buf(),
        kind,
    };
    let metadata = std::fs::metadata(path).map_err(|e| fail(ReadErrorKind::Io(e)))?;
    match not_regular(&metadata) {
        Some(what) => Err(fail(ReadErrorKind::NotRegular(what))),
        None => Ok(()),
    }
}

/// The bytes of the regular file `path`, at most `cap` of them.
pub fn read_bytes(path: &Path, cap: u64) -> Result<Vec<u8>, ReadError> {
    let fail = |kind| ReadError {
        path: path.to_path_buf(),
        kind,
    };
    let check = |metadata: &Metadata| match not_regular(metadata) {
        Some(what) => Err(fail(ReadErrorKind::NotRegular(what))),
        None if metadata.len() > cap => Err(fail(ReadErrorKind::TooLarge {
            size: Some(metadata.len()),
            cap,
        })),
        None => Ok(()),
    };
    check(&std::fs::metadata(path).map_err(|e| fail(ReadErrorKind::Io(e)))?)?;
    let file = open_nonblocking(path).map_err(|e| fail(ReadErrorKind::Io(e)))?;
    let metadata = file.metadata().map_err(|e| fail(ReadErrorKind::Io(e)))?;
    check(&metadata)?;
    let mut bytes = Vec::with_capacity(usize::try_from(metadata.len()).unwrap_or(0));
    file.take(cap.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| fail(ReadErrorKind::Io(e)))?;
    if bytes.len() as u64 > cap {
        return Err(fail(ReadErrorKind::TooLarge { size: None, cap }));
    }
    Ok(bytes)
}

/// The text of the regular file `path` (UTF-8, at most `cap` bytes).
pub fn read_text(path: &Path, cap: u64) -> Result<String, ReadError> {
    let bytes = read_bytes(path, cap)?;
    String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..valid]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        ReadError {
            path: path.to_path_buf(),
            kind: ReadErrorKind::NotUtf8 { line },
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_and_invisible_characters_are_escaped_once() {
        assert_eq!(printable("plain/path.off"), "plain/path.off");
        assert!(matches!(printable("plain"), Cow::Borrowed(_)));
        assert_eq!(
            printable("a\nmu = 2\x1b[31m\r\t\x7f\u{9b}\u{202e}\u{feff}é"),
            "a\\nmu = 2\\x1b[31m\\r\\t\\x7f\\u{9b}\\u{202e}\\u{feff}é"
        );
        let once = printable("x\u{0}y\u{2028}").into_owned();
        assert_eq!(once, "x\\x00y\\u{2028}");
        assert_eq!(printable(&once), once, "escaping twice changes nothing");
        assert_eq!(printable_lines("a\x1b\nb\rc\n"), "a\\x1b\nb\\rc\n");
        assert_eq!(shown(Path::new("dir\n/x\x1b.off")), "dir\\n/x\\x1b.off");
        let json = serde_json::json!({"a\u{202e}": "x\u{7f}\u{9b}\n\u{e0041}"});
        let text = serde_json::to_string_pretty(&json).unwrap();
        let shown_json = printable_json(&text);
        assert!(
            !shown_json.chars().any(|c| c != '\n' && non_printing(c)),
            "{shown_json}"
        );
        assert_eq!(
            serde_json::from_str::<serde_json::Value>(&shown_json).unwrap(),
            json
        );
        assert!(shown_json.contains("\\udb40\\udc41"), "{shown_json}");
        for c in [
            '\u{0}', '\u{1f}', '\u{7f}', '\u{85}', '\u{9f}', '\u{200b}', '\u{2066}',
        ] {
            assert!(non_printing(c), "{c:?}");
        }
        for c in [' ', 'a', '~', 'é', '\u{3b1}', '\u{fffd}', '\u{1f600}'] {
            assert!(!non_printing(c), "{c:?}");
        }
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("certify-grasp-io-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    #[test]
    fn regular_files_are_read_whole_up_to_the_cap() {
        let path = scratch("ten.txt");
        std::fs::write(&path, b"0123456789").unwrap();
        assert_eq!(read_bytes(&path, 10).unwrap(), b"0123456789");
        let e = read_bytes(&path, 9).unwrap_err();
        assert!(matches!(
            e.kind,
            ReadErrorKind::TooLarge {
                size: Some(10),
                cap: 9
            }
        ));
        assert!(e.to_string().contains("ten.txt"), "{e}");
        assert!(e.to_string().contains("limit of 9 bytes"), "{e}");
        // A regular file whose length says 0 but which has more: read up to the cap only.
        #[cfg(target_os = "linux")]
        {
            let e = read_bytes(Path::new("/proc/self/maps"), 9).unwrap_err();
            assert!(
                matches!(e.kind, ReadErrorKind::TooLarge { size: None, cap: 9 }),
                "{e}"
            );
            assert!(e.to_string().contains("the file has more bytes"), "{e}");
        }
    }

    #[test]
    fn special_files_are_refused_without_reading() {
        let dir = scratch("");
        let e = read_bytes(&dir, 100).unwrap_err();
        assert!(matches!(e.kind, ReadErrorKind::NotRegular("a directory")));
        #[cfg(unix)]
        {
            let e = read_bytes(Path::new("/dev/zero"), 100).unwrap_err();
            assert!(
                matches!(e.kind, ReadErrorKind::NotRegular("a device")),
                "{e}"
            );
            assert!(e.to_string().starts_with("/dev/zero: "), "{e}");
        }
        #[cfg(unix)]
        {
            // Opening a FIFO for reading would wait for a writer: it is refused first.
            let fifo = scratch("fifo");
            let _ = std::fs::remove_file(&fifo);
            let name = std::ffi::CString::new(fifo.to_string_lossy().as_bytes()).unwrap();
            // SAFETY: `name` is a valid NUL-terminated path.
            assert_eq!(unsafe { libc::mkfifo(name.as_ptr(), 0o600) }, 0);
            let e = read_bytes(&fifo, 100).unwrap_err();
            assert!(
                matches!(e.kind, ReadErrorKind::NotRegular("a FIFO (named pipe)")),
                "{e}"
            );
        }
        let e = read_bytes(&scratch("missing"), 100).unwrap_err();
        assert!(matches!(e.kind, ReadErrorKind::Io(_)));
    }

    #[test]
    fn text_errors_name_the_line() {
        let path = scratch("latin1.txt");
        std::fs::write(&path, b"ok\nok\n\xe9t\xe9\n").unwrap();
        let e = read_text(&path, 100).unwrap_err();
        assert!(matches!(e.kind, ReadErrorKind::NotUtf8 { line: 3 }), "{e}");
    }
}
