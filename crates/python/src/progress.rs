//! Progress bars for long calls, off unless asked for (`progress=True`), and then drawn only
//! on a terminal.
use indicatif::{ProgressBar, ProgressStyle};

/// A bar of `len` steps, hidden unless `on`.
pub fn bar(on: bool, len: u64, msg: &str) -> ProgressBar {
    if !on {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    pb.set_message(msg.to_string());
    pb
}

/// A spinner showing the current stage, hidden unless `on`.
pub fn spinner(on: bool, msg: &str) -> ProgressBar {
    if !on {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new_spinner();
    pb.enable_steady_tick(std::time::Duration::from_millis(200));
    pb.set_message(msg.to_string());
    pb
}
