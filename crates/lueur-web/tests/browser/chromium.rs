//! Headless Chromium, run once per page: it loads the address, lets the
//! page run for a budget of virtual time, and prints the page's DOM, from
//! which the page's report is read (`data-lueur-*` on `<body>`: status,
//! error, messages, and the 3-D view of the first frame after the key
//! script as a PNG data URL), and what the page's error box shows. WebGL2 comes from SwiftShader, Chromium's
//! CPU renderer, so no GPU is needed.

use std::path::PathBuf;
use std::process::Command;
use std::sync::Mutex;

/// One browser at a time: the tests run in parallel, and two software
/// renderers on a small machine would each miss their time budget.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// What a page reported.
#[derive(Debug, Default)]
pub struct Report {
    /// `loading`, `ready` or `error` (empty: the page never said).
    pub status: String,
    /// Why the page could not start.
    pub error: String,
    /// What the panel lists, one a line.
    pub messages: String,
    /// The text of the page's error box (`<pre id="error">`), empty while
    /// it is hidden.
    pub shown: String,
    /// The PNG of the first frame after the key script.
    pub picture: Option<Vec<u8>>,
    /// What the browser printed about the page (console lines, errors),
    /// for a failure's message.
    pub console: String,
}

/// The browser to run: `$CHROMIUM`, else `chromium`.
pub fn binary() -> PathBuf {
    std::env::var_os("CHROMIUM")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("chromium"))
}

/// Loads `url` in a `width`×`height` window for `budget_ms` of virtual
/// time.
pub fn load(url: &str, width: u32, height: u32, budget_ms: u32) -> Result<Report, String> {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let profile = std::env::temp_dir().join(format!("lueur-chromium-{}", std::process::id()));
    let out = Command::new(binary())
        .args([
            "--headless=new",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            // Root in a container has no user namespace to sandbox with.
            "--no-sandbox",
            "--no-first-run",
            "--disable-dev-shm-usage",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--log-level=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--window-size={width},{height}"))
        .arg(format!("--virtual-time-budget={budget_ms}"))
        .arg("--dump-dom")
        .arg(url)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", binary().display()))?;
    let _ = std::fs::remove_dir_all(&profile);
    let dom = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let console: Vec<&str> = stderr
        .lines()
        .filter(|l| l.contains("CONSOLE") || l.contains("lueur"))
        .collect();
    if !out.status.success() && dom.is_empty() {
        return Err(format!(
            "{} failed ({}):\n{}",
            binary().display(),
            out.status,
            stderr.lines().rev().take(20).collect::<Vec<_>>().join("\n")
        ));
    }
    let body = dom.find("<body").map(|i| &dom[i..]).unwrap_or("");
    let body = &body[..body.find('>').unwrap_or(body.len())];
    let picture = match attribute(body, "picture") {
        Some(url) => {
            let data = url
                .strip_prefix("data:image/png;base64,")
                .ok_or("data-lueur-picture is not a PNG data URL")?;
            Some(base64(data)?)
        }
        None => None,
    };
    Ok(Report {
        status: attribute(body, "status").unwrap_or_default(),
        error: attribute(body, "error").unwrap_or_default(),
        messages: attribute(body, "messages").unwrap_or_default(),
        shown: error_box(&dom).unwrap_or_default(),
        picture,
        console: console.join("\n"),
    })
}

/// The text of `<pre id="error">` in a serialised page, unless it is
/// hidden.
fn error_box(dom: &str) -> Option<String> {
    let start = dom.find("<pre id=\"error\"")?;
    let tag_len = dom[start..].find('>')?;
    if dom[start..start + tag_len].contains(" hidden") {
        return None;
    }
    let text = &dom[start + tag_len + 1..];
    Some(unescape(&text[..text.find("</pre>")?]))
}

/// The value of `data-lueur-NAME` in a serialised start tag.
fn attribute(tag: &str, name: &str) -> Option<String> {
    let key = format!(" data-lueur-{name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(unescape(&tag[start..start + len]))
}

/// Text of serialised HTML, its entities replaced: exactly those the HTML
/// serialisation algorithm writes (`&amp;`, `&nbsp;`, and `&quot;` in
/// attributes, `&lt;` and `&gt;` in text), `&amp;` last.
fn unescape(text: &str) -> String {
    text.replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&nbsp;", "\u{a0}")
        .replace("&amp;", "&")
}

/// Decodes the standard, padded base64 of a data URL.
fn base64(text: &str) -> Result<Vec<u8>, String> {
    use base64::Engine as _;
    base64::engine::general_purpose::STANDARD
        .decode(text)
        .map_err(|e| format!("the picture's data URL is not base64: {e}"))
}

#[test]
fn the_report_is_read_from_the_body_tag() {
    let tag =
        r#"<body data-lueur-status="error" data-lueur-error="keys=: `zz` &quot;x&quot; &amp; y""#;
    assert_eq!(attribute(tag, "status").as_deref(), Some("error"));
    assert_eq!(
        attribute(tag, "error").as_deref(),
        Some("keys=: `zz` \"x\" & y")
    );
    assert_eq!(attribute(tag, "picture"), None);
    let page = r#"<body><pre id="error">scene=`a&amp;b`: x</pre><pre id="other"></pre>"#;
    assert_eq!(error_box(page).as_deref(), Some("scene=`a&b`: x"));
    assert_eq!(error_box(r#"<pre id="error" hidden="">old</pre>"#), None);
    assert_eq!(base64("bHVldXI=").unwrap(), b"lueur");
    assert!(base64("bH*l").is_err());
}
