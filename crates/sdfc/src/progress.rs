//! Progress on stderr for work that takes longer than a second: a stage that is still running
//! after a second says so, and says how long it took when it ends. Output is plain lines, so a
//! redirected stderr gets readable text; only frame counters on a terminal rewrite one line.

use std::io::{IsTerminal, Write};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How long work may run before it is worth a line: a second, or `SDFC_PROGRESS_AFTER_MS`
/// milliseconds (the tests set 0 to see every stage).
fn quiet() -> Duration {
    std::env::var("SDFC_PROGRESS_AFTER_MS")
        .ok()
        .and_then(|v| v.parse().ok())
        .map_or(Duration::from_secs(1), Duration::from_millis)
}

/// Runs `work`; if it is still running after a second, prints `sdfc: LABEL...` and, when it
/// ends, how long it took, with `why` (what makes it slow) where given.
pub fn stage<T>(label: &str, why: Option<&str>, work: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let (done, wait) = mpsc::channel::<()>();
    let quiet = quiet();
    std::thread::scope(|s| {
        let watchdog = s.spawn(move || {
            let late =
                quiet.is_zero() || wait.recv_timeout(quiet) == Err(mpsc::RecvTimeoutError::Timeout);
            if late {
                match why {
                    Some(why) => eprintln!("sdfc: {label}... ({why})"),
                    None => eprintln!("sdfc: {label}..."),
                }
                true
            } else {
                false
            }
        });
        let out = work();
        let _ = done.send(());
        if watchdog.join().unwrap_or(false) {
            eprintln!(
                "sdfc: {label}: done in {:.1} s",
                start.elapsed().as_secs_f64()
            );
        }
        out
    })
}

/// A frame counter: on a terminal one line rewritten in place, otherwise one line per frame.
pub struct Frames {
    total: usize,
    terminal: bool,
}

impl Frames {
    /// A counter of `total` frames.
    pub fn new(total: usize) -> Frames {
        Frames {
            total,
            terminal: std::io::stderr().is_terminal(),
        }
    }

    /// Reports that frame `index` (from 0), at scene time `time`, is done.
    pub fn done(&self, index: usize, time: f32) {
        let line = format!(
            "sdfc: frame {}/{} (time {time:.3} s)",
            index + 1,
            self.total
        );
        let mut err = std::io::stderr().lock();
        if self.terminal {
            let end = if index + 1 == self.total { "\n" } else { "" };
            let _ = write!(err, "\r\x1b[2K{line}{end}");
            let _ = err.flush();
        } else {
            let _ = writeln!(err, "{line}");
        }
    }
}
