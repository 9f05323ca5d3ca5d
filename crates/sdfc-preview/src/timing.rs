//! The scene clock (`time`, pausable) and the frame-time average shown in the title.

use std::time::{Duration, Instant};

/// How long the frame-time average runs before it is shown.
const WINDOW: Duration = Duration::from_millis(500);

/// Seconds of scene time, advancing with the wall clock unless paused.
#[derive(Debug, Clone, Copy)]
pub struct Clock {
    seconds: f64,
    paused: bool,
    last: Instant,
}

impl Clock {
    /// A running clock at 0 s.
    pub fn start(now: Instant) -> Clock {
        Clock {
            seconds: 0.0,
            paused: false,
            last: now,
        }
    }

    /// Scene time at `now`, in seconds.
    pub fn time(&mut self, now: Instant) -> f32 {
        if !self.paused {
            self.seconds += now.saturating_duration_since(self.last).as_secs_f64();
        }
        self.last = now;
        self.seconds as f32
    }

    /// Pauses or resumes at `now`.
    pub fn toggle(&mut self, now: Instant) {
        self.time(now);
        self.paused = !self.paused;
    }

    /// Whether time is stopped.
    pub fn paused(&self) -> bool {
        self.paused
    }
}

/// Average milliseconds between presented frames, refreshed every half second.
#[derive(Debug, Clone, Copy)]
pub struct FrameTimer {
    since: Option<Instant>,
    frames: u32,
    shown: Option<f64>,
}

impl FrameTimer {
    /// A timer that has seen no frame.
    pub fn new() -> FrameTimer {
        FrameTimer {
            since: None,
            frames: 0,
            shown: None,
        }
    }

    /// Records a frame presented at `now`; true when the shown average changed.
    pub fn frame(&mut self, now: Instant) -> bool {
        let Some(since) = self.since else {
            self.since = Some(now);
            self.frames = 0;
            return false;
        };
        self.frames += 1;
        let span = now.saturating_duration_since(since);
        if span < WINDOW {
            return false;
        }
        let ms = span.as_secs_f64() * 1000.0 / f64::from(self.frames);
        self.since = Some(now);
        self.frames = 0;
        let changed = self.shown.is_none_or(|old| (old - ms).abs() >= 0.05);
        self.shown = Some(ms);
        changed
    }

    /// Forgets the gap before the next frame (after an idle pause, which is not frame time).
    pub fn restart(&mut self) {
        self.since = None;
        self.frames = 0;
    }

    /// The average shown, once half a second of frames has been seen.
    pub fn ms(&self) -> Option<f64> {
        self.shown
    }
}

impl Default for FrameTimer {
    fn default() -> Self {
        FrameTimer::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clock_runs_and_pauses() {
        let t0 = Instant::now();
        let mut c = Clock::start(t0);
        assert_eq!(c.time(t0), 0.0);
        let t1 = t0 + Duration::from_millis(1500);
        assert!((c.time(t1) - 1.5).abs() < 1e-6);
        c.toggle(t1);
        assert!(c.paused());
        let t2 = t1 + Duration::from_secs(10);
        assert!((c.time(t2) - 1.5).abs() < 1e-6);
        c.toggle(t2);
        let t3 = t2 + Duration::from_millis(500);
        assert!((c.time(t3) - 2.0).abs() < 1e-6);
        // A clock read out of order does not run backwards.
        assert!((c.time(t0) - 2.0).abs() < 1e-6);
    }

    #[test]
    fn frame_time_is_averaged_over_half_a_second() {
        let t0 = Instant::now();
        let mut f = FrameTimer::new();
        assert!(!f.frame(t0));
        let mut t = t0;
        let mut changed = false;
        for _ in 0..30 {
            t += Duration::from_millis(20);
            changed |= f.frame(t);
        }
        assert!(changed);
        let ms = f.ms().unwrap();
        assert!((ms - 20.0).abs() < 0.01, "{ms}");
        f.restart();
        assert!(!f.frame(t + Duration::from_secs(60)));
        assert_eq!(f.ms(), Some(ms));
    }
}
