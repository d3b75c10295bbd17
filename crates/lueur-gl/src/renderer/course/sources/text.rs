//! The text of a course file as a student saved it: bytes from Windows
//! editors (a UTF-8 byte-order mark, Windows-1252 accents in comments,
//! CRLF line ends, NUL padding) become the text the driver is given, with
//! a note for each change a student should know of; and the two checks a
//! file's text must pass before a driver sees it (no NUL inside, a
//! `#version` line first). No GL, no file system; Windows-1252 is
//! decoded as models are (`lueur_mesh::text`).

use lueur_mesh::text::windows_1252;

/// A file's bytes as text, and what was done to them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Decoded {
    /// The text, with LF line ends.
    pub text: String,
    /// One sentence per change, for the student.
    pub notes: Vec<String>,
}

fn utf16(bytes: &[u8], unit: fn([u8; 2]) -> u16) -> String {
    let units = bytes.chunks_exact(2).map(|p| unit([p[0], p[1]]));
    char::decode_utf16(units)
        .map(|c| c.unwrap_or(char::REPLACEMENT_CHARACTER))
        .collect()
}

/// Decodes a course file's bytes: UTF-8 as it is (a byte-order mark
/// first is removed), UTF-16 when it starts with its byte-order mark
/// (Notepad's "Unicode"), anything else as Windows-1252; then CRLF and
/// lone CR become LF, so a line's number is the one the student's editor
/// shows, and NUL bytes at the end (padding some tools write) go.
pub(super) fn decode(bytes: &[u8]) -> Decoded {
    let mut notes = Vec::new();
    let text = if let Some(rest) = bytes.strip_prefix(b"\xEF\xBB\xBF") {
        notes.push("starts with a UTF-8 byte-order mark (Notepad writes one): removed".into());
        String::from_utf8(rest.to_vec()).unwrap_or_else(|_| {
            notes.push("read as Windows-1252 (Latin-1): not UTF-8".into());
            rest.iter().copied().map(windows_1252).collect()
        })
    } else if let Some(rest) = bytes.strip_prefix(b"\xFF\xFE") {
        notes.push("read as UTF-16 (Notepad's \"Unicode\"): not UTF-8".into());
        utf16(rest, u16::from_le_bytes)
    } else if let Some(rest) = bytes.strip_prefix(b"\xFE\xFF") {
        notes.push("read as UTF-16 (Notepad's \"Unicode\"): not UTF-8".into());
        utf16(rest, u16::from_be_bytes)
    } else {
        match std::str::from_utf8(bytes) {
            Ok(s) => s.to_string(),
            Err(_) => {
                notes.push("read as Windows-1252 (Latin-1): not UTF-8".into());
                bytes.iter().copied().map(windows_1252).collect()
            }
        }
    };
    let text = text.replace("\r\n", "\n").replace('\r', "\n");
    let kept = text.trim_end_matches('\0').len();
    let padding = text.len() - kept;
    if padding > 0 {
        let bytes = if padding == 1 { "byte" } else { "bytes" };
        notes.push(format!(
            "{padding} NUL {bytes} at the end (padding): removed"
        ));
    }
    Decoded {
        text: text[..kept].to_string(),
        notes,
    }
}

/// The line of the first NUL character of `text`, if it has one: a
/// driver takes it for the end of the text.
pub(super) fn nul_line(text: &str) -> Option<usize> {
    text.find('\0').map(|at| line_at(text, at))
}

fn line_at(text: &str, at: usize) -> usize {
    text.as_bytes()[..at]
        .iter()
        .filter(|b| **b == b'\n')
        .count()
        + 1
}

/// The first thing of `text` after blank lines and comments, unless it
/// is a `#version` line (which GLSL wants first): its line and the line's
/// text, or `(1, None)` for a text of nothing but comments.
pub(super) fn before_version(text: &str) -> Option<(usize, Option<String>)> {
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            c if c.is_ascii_whitespace() => i += 1,
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i < b.len() && !(b[i] == b'*' && b.get(i + 1) == Some(&b'/')) {
                    i += 1;
                }
                i = (i + 2).min(b.len());
            }
            // Only ASCII bytes were stepped over outside comments, and a
            // comment ends on ASCII: `i` starts a character.
            _ => {
                let end = text[i..].find('\n').map_or(text.len(), |n| i + n);
                let first = text[i..end].trim_end();
                let is_version = first
                    .strip_prefix('#')
                    .is_some_and(|d| d.trim_start().starts_with("version"));
                if is_version {
                    return None;
                }
                let shown: String = first.chars().take(60).collect();
                return Some((line_at(text, i), Some(shown)));
            }
        }
    }
    Some((1, None))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf8_is_used_as_it_is() {
        let d = decode("#version 410\n// éclairage « à » 20 °C €\n".as_bytes());
        assert_eq!(d.text, "#version 410\n// éclairage « à » 20 °C €\n");
        assert!(d.notes.is_empty(), "{:?}", d.notes);
    }

    #[test]
    fn latin1_and_windows_1252_bytes_read_as_windows_1252() {
        // é, «, », ° are Latin-1; € (0x80), ’ (0x92) and œ (0x9C) are
        // Windows-1252's own.
        let d = decode(b"// \xE9t\xE9 \xAB 20 \xB0C \xBB \x80 l\x92\x9Cil\n");
        assert_eq!(d.text, "// été « 20 °C » € l’œil\n");
        assert_eq!(d.notes, ["read as Windows-1252 (Latin-1): not UTF-8"]);
        // The five bytes Windows-1252 leaves undefined stay Latin-1's.
        assert_eq!(
            decode(b"\x81\x8D\x8F\x90\x9D").text,
            "\u{81}\u{8D}\u{8F}\u{90}\u{9D}"
        );
        assert_eq!(decode(b"\x9F\xFF").text, "Ÿÿ");
    }

    #[test]
    fn a_byte_order_mark_is_removed_with_a_note() {
        let d = decode(b"\xEF\xBB\xBF#version 410\n");
        assert_eq!(d.text, "#version 410\n");
        assert_eq!(d.notes.len(), 1);
        assert!(d.notes[0].contains("byte-order mark"), "{:?}", d.notes);
        assert!(d.notes[0].contains("Notepad"), "{:?}", d.notes);
        let d = decode(b"\xEF\xBB\xBF// \xE9\n");
        assert_eq!(d.text, "// é\n");
        assert_eq!(d.notes.len(), 2, "{:?}", d.notes);
    }

    #[test]
    fn utf16_with_its_mark_is_read() {
        let le: Vec<u8> = [0xFF, 0xFE]
            .into_iter()
            .chain("#v é\r\n".encode_utf16().flat_map(u16::to_le_bytes))
            .collect();
        let be: Vec<u8> = [0xFE, 0xFF]
            .into_iter()
            .chain("#v é\r\n".encode_utf16().flat_map(u16::to_be_bytes))
            .collect();
        for bytes in [le, be] {
            let d = decode(&bytes);
            assert_eq!(d.text, "#v é\n");
            assert!(d.notes[0].contains("UTF-16"), "{:?}", d.notes);
        }
    }

    #[test]
    fn crlf_and_lone_cr_become_lf_and_keep_the_lines() {
        let crlf = decode(b"#version 410\r\n\r\nvoid main()\r\n{\r\n}\r\n");
        assert_eq!(crlf.text, "#version 410\n\nvoid main()\n{\n}\n");
        assert_eq!(crlf.text.lines().count(), 5);
        let cr = decode(b"#version 410\r\rvoid main()\r{\r}\r");
        assert_eq!(cr.text, crlf.text);
        assert!(crlf.notes.is_empty() && cr.notes.is_empty());
        // Windows-1252 with CRLF: both at once.
        let both = decode(b"// \xE9\r\nx\r\n");
        assert_eq!(both.text, "// é\nx\n");
    }

    #[test]
    fn nul_padding_at_the_end_is_removed_with_a_note() {
        let d = decode(b"#version 410\nvoid main() {}\n\0\0\0");
        assert_eq!(d.text, "#version 410\nvoid main() {}\n");
        assert_eq!(d.notes, ["3 NUL bytes at the end (padding): removed"]);
        assert_eq!(nul_line(&d.text), None);
        assert_eq!(
            decode(b"x\0").notes,
            ["1 NUL byte at the end (padding): removed"]
        );
        assert_eq!(decode(b"\0\0").text, "");
    }

    #[test]
    fn a_nul_inside_is_kept_and_found_on_its_line() {
        let d = decode(b"#version 410\r\n// ok\r\nvoid\0 main() {}\r\n");
        assert_eq!(nul_line(&d.text), Some(3));
        assert!(d.notes.is_empty());
        assert_eq!(nul_line("\0"), Some(1));
    }

    #[test]
    fn the_version_line_comes_first_after_comments_and_blank_lines() {
        assert_eq!(before_version("#version 410\n"), None);
        assert_eq!(before_version("  # version 410 core\n"), None);
        assert_eq!(
            before_version("// TP3, Gouraud\n/* by\n   me */\n\n#version 410\n"),
            None
        );
        assert_eq!(
            before_version("// TP3\n\nuniform mat4 m; // later\n#version 410\n"),
            Some((3, Some("uniform mat4 m; // later".into())))
        );
        assert_eq!(
            before_version("/* a\nb */ void main() {}"),
            Some((2, Some("void main() {}".into())))
        );
        assert_eq!(before_version("// only a comment\n"), Some((1, None)));
        assert_eq!(before_version("/* open"), Some((1, None)));
        assert_eq!(
            before_version("#extension GL_foo : enable\n#version 410"),
            Some((1, Some("#extension GL_foo : enable".into())))
        );
    }
}
