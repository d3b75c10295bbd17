//! Focus in a real window, on a private Xvfb display driven by xdotool:
//! Tab, which a panel uses to move between its widgets, must not leave the
//! shortcuts dead. It needs Xvfb and xdotool, so a plain `cargo test`
//! reports it ignored and `cargo test --test system -- --ignored` runs it.

use std::time::Duration;

use super::Scratch;
use crate::xwindow::{Xvfb, pngs, wait_exit, wait_until};

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn after_tab_the_shortcuts_still_work() {
    let x = Xvfb::start("640x480x24");
    let s = Scratch::new("window-focus");
    // The pointer over the 3-D view, away from the panel.
    let (mut viewer, _) = x.open_viewer(&s.0, &["--size", "400x300", "--dt", "0.016"], (390, 290));
    std::thread::sleep(Duration::from_millis(500));

    // Tab, then F12: the screenshot is still taken.
    x.xdotool(&["key", "Tab"]);
    std::thread::sleep(Duration::from_millis(300));
    x.xdotool(&["key", "F12"]);
    let shot = wait_until(Duration::from_secs(30), || !pngs(&s.0).is_empty());
    assert!(shot, "F12 after Tab took no screenshot");

    // More Tabs, then `q`: the viewer quits.
    for _ in 0..3 {
        x.xdotool(&["key", "Tab"]);
        std::thread::sleep(Duration::from_millis(200));
    }
    x.xdotool(&["key", "q"]);
    let status = wait_exit(&mut viewer, Duration::from_secs(30));
    assert!(status.is_some(), "`q` after Tab did not quit");
    assert!(
        status.is_some_and(|s| s.success()),
        "exit status {status:?}"
    );
}
