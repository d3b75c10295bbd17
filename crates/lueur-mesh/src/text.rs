//! The text of an OBJ or MTL file as a student saved it: UTF-8 as it is
//! (a byte-order mark first is removed, as Notepad writes one), anything
//! else but binary bytes as Windows-1252 (Latin-1 accents from Windows
//! editors), with a note saying so; a file holding NUL or other control
//! bytes is not text (an image named as a model, or text saved as
//! UTF-16) and is refused with the line that holds them. [`windows_1252`]
//! is also the course files' decoder's.

use std::borrow::Cow;

/// The characters of Windows-1252's bytes 0x80 to 0x9F, where it differs
/// from Latin-1; the five it leaves undefined keep their Latin-1 control
/// characters, as browsers decode them.
const WINDOWS_1252_80_9F: [char; 32] = [
    '\u{20AC}', '\u{0081}', '\u{201A}', '\u{0192}', '\u{201E}', '\u{2026}', '\u{2020}', '\u{2021}',
    '\u{02C6}', '\u{2030}', '\u{0160}', '\u{2039}', '\u{0152}', '\u{008D}', '\u{017D}', '\u{008F}',
    '\u{0090}', '\u{2018}', '\u{2019}', '\u{201C}', '\u{201D}', '\u{2022}', '\u{2013}', '\u{2014}',
    '\u{02DC}', '\u{2122}', '\u{0161}', '\u{203A}', '\u{0153}', '\u{009D}', '\u{017E}', '\u{0178}',
];

/// The note a file read as Windows-1252 gets.
pub(crate) const READ_AS_WINDOWS_1252: &str = "read as Windows-1252 (Latin-1): not UTF-8";

/// The character of one Windows-1252 byte (shared with the course
/// files' decoder).
pub fn windows_1252(byte: u8) -> char {
    match byte {
        0x80..=0x9F => WINDOWS_1252_80_9F[usize::from(byte - 0x80)],
        // The rest is Latin-1, whose bytes are the first 256 code points.
        _ => char::from(byte),
    }
}

/// A byte no text file holds: the C0 controls but tab, line feed, form
/// feed and carriage return, and DEL.
fn is_binary(byte: u8) -> bool {
    (byte < 0x20 && !matches!(byte, b'\t' | b'\n' | b'\x0C' | b'\r')) || byte == 0x7F
}

/// `bytes` as UTF-8 text for the parser, and the note to give when they
/// were not UTF-8; an error naming the line when they are not text.
pub(crate) fn model_text(bytes: &[u8]) -> Result<(Cow<'_, [u8]>, Option<&'static str>), String> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    if std::str::from_utf8(bytes).is_ok() {
        return Ok((Cow::Borrowed(bytes), None));
    }
    if let Some(at) = bytes.iter().position(|&b| is_binary(b)) {
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        return Err(format!(
            "line {line} is not valid UTF-8 text: it holds control bytes (a binary file such \
             as an image, or text saved as UTF-16: save it as UTF-8)"
        ));
    }
    let text: String = bytes.iter().copied().map(windows_1252).collect();
    Ok((Cow::Owned(text.into_bytes()), Some(READ_AS_WINDOWS_1252)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf8_is_kept_and_its_byte_order_mark_removed() {
        let (t, note) = model_text("v 0 0 0 # modèle\n".as_bytes()).unwrap();
        assert_eq!(&*t, "v 0 0 0 # modèle\n".as_bytes());
        assert!(matches!(t, Cow::Borrowed(_)) && note.is_none());
        let (t, note) = model_text(b"\xEF\xBB\xBFnewmtl a\n").unwrap();
        assert_eq!(&*t, b"newmtl a\n");
        assert!(note.is_none());
        let (t, _) = model_text(b"").unwrap();
        assert!(t.is_empty());
    }

    #[test]
    fn latin1_and_windows_1252_become_their_characters() {
        let (t, note) =
            model_text(b"map_Kd C:\\Users\\\xe9tudiant\\r\xe9gl\xe9e.png \x80\x9c\r\n").unwrap();
        assert_eq!(
            std::str::from_utf8(&t).unwrap(),
            "map_Kd C:\\Users\\étudiant\\réglée.png €œ\r\n"
        );
        assert_eq!(note, Some(READ_AS_WINDOWS_1252));
        // Every byte decodes, the undefined five included.
        let all: Vec<u8> = (0x80..=0xFF).collect();
        let (t, _) = model_text(&all).unwrap();
        assert_eq!(std::str::from_utf8(&t).unwrap().chars().count(), 128);
    }

    #[test]
    fn binary_bytes_are_refused_naming_their_line() {
        // A JPEG's first bytes; a PNG's; UTF-16 text; a NUL on line 3.
        for (bytes, line) in [
            (&b"\xFF\xD8\xFF\xE0\x00\x10JFIF\x00"[..], 1),
            (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", 2),
            (b"\xFF\xFEv\x00 \x000\x00", 1),
            (b"v 0 0 0\n# \xe9\n\x00\n", 3),
        ] {
            let e = model_text(bytes).unwrap_err();
            assert!(
                e.starts_with(&format!("line {line} is not valid UTF-8 text")),
                "{e}"
            );
        }
        // Valid UTF-8 is read as it is, control bytes and all (the
        // parser judges it).
        assert!(model_text(b"v 0 0 0\x00\n").is_ok());
    }
}
