//! The progress bar every long step shows (the benchmark's phases, map reductions, cone-map
//! builds, big decodes): one style, on stderr, hidden where stderr is not a terminal.

/// A bar over `len` steps saying `message`.
pub fn bar(len: usize, message: impl Into<String>) -> indicatif::ProgressBar {
    let progress = indicatif::ProgressBar::new(len as u64);
    progress.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg} [{elapsed}]")
            .expect("valid template"),
    );
    progress.set_message(message.into());
    progress
}
