//! [`Assembled`], a stage's assembled source, and the rewriting of a
//! driver's log so that each message names the file and line it came from.

/// A stage's assembled source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Assembled {
    /// What the driver compiles.
    pub text: String,
    /// File name of each GLSL source-string number.
    pub files: Vec<String>,
}

impl Assembled {
    /// Rewrites a driver log so each message starts with `file:line:`.
    /// Understands Mesa's `0:12(5): error: …`, NVIDIA's
    /// `0(12) : error C0000: …` and ANGLE's (browsers') `ERROR: 0:12: …`;
    /// other lines pass through.
    pub fn rewrite_log(&self, log: &str) -> String {
        log.lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| self.rewrite_line(l))
            .collect::<Vec<_>>()
            .join("\n")
    }

    fn rewrite_line(&self, line: &str) -> String {
        // ANGLE puts the kind first; the other drivers put it in the message.
        let (kind, rest) = [("ERROR: ", "error: "), ("WARNING: ", "warning: ")]
            .iter()
            .find_map(|(prefix, kind)| line.strip_prefix(prefix).map(|r| (*kind, r)))
            .unwrap_or(("", line));
        match self.locate(rest) {
            Some((file, line_no, message)) => format!("{file}:{line_no}: {kind}{message}"),
            None => line.to_string(),
        }
    }

    /// The file, line and message of a driver message that starts with
    /// `source:line` or `source(line)`.
    fn locate<'a>(&'a self, line: &'a str) -> Option<(&'a str, usize, &'a str)> {
        let digits = |s: &str| s.chars().take_while(char::is_ascii_digit).count();
        let n = digits(line);
        let source = line[..n].parse::<usize>().ok()?;
        let rest = &line[n..];
        let (sep, after) = match rest.chars().next() {
            Some(c @ (':' | '(')) => (c, &rest[1..]),
            _ => return None,
        };
        let m = digits(after);
        let line_no = after[..m].parse::<usize>().ok()?;
        let mut tail = &after[m..];
        tail = match sep {
            ':' => tail
                .strip_prefix('(')
                .map_or(tail, |t| t.split_once(')').map_or(t, |(_, r)| r)),
            _ => tail.strip_prefix(')').unwrap_or(tail),
        };
        let message = tail.trim_start_matches([' ', ':']).trim();
        let file = self.files.get(source)?;
        Some((file, line_no, message))
    }
}
