//! The window title: scene name, frame time, view mode, and the first error while stale.

use sdfc_render::View;

/// The longest error shown in the title, in characters; the terminal has the whole report.
const MAX_ERROR_CHARS: usize = 120;

/// What the title shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Status<'a> {
    /// The scene's display name.
    pub name: &'a str,
    /// Milliseconds per frame, once measured.
    pub frame_ms: Option<f64>,
    /// Shaded or step view.
    pub view: View,
    /// Whether time is paused.
    pub paused: bool,
    /// The first error of the file on disk, when it does not compile.
    pub stale: Option<&'a str>,
}

/// The view mode's word in the title.
pub fn view_name(view: View) -> &'static str {
    match view {
        View::Shaded => "shaded",
        View::Steps => "step count",
    }
}

/// The title text: `name - 12.3 ms - shaded [- paused] [- STALE: 2:11: ...] - sdfc preview`.
pub fn title(s: &Status<'_>) -> String {
    let mut t = s.name.to_string();
    match s.frame_ms {
        Some(ms) if ms.is_finite() => t.push_str(&format!(" - {ms:.1} ms")),
        _ => t.push_str(" - ... ms"),
    }
    t.push_str(" - ");
    t.push_str(view_name(s.view));
    if s.paused {
        t.push_str(" - paused");
    }
    if let Some(e) = s.stale {
        t.push_str(" - STALE: ");
        t.push_str(&shorten(e));
    }
    t.push_str(" - sdfc preview");
    t
}

/// The first line of `e`, cut to [`MAX_ERROR_CHARS`] characters.
fn shorten(e: &str) -> String {
    let line = e.lines().next().unwrap_or("").trim();
    if line.chars().count() <= MAX_ERROR_CHARS {
        line.to_string()
    } else {
        let cut: String = line.chars().take(MAX_ERROR_CHARS - 3).collect();
        format!("{cut}...")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status() -> Status<'static> {
        Status {
            name: "Task 1: a unit cube",
            frame_ms: Some(16.66),
            view: View::Shaded,
            paused: false,
            stale: None,
        }
    }

    #[test]
    fn shows_name_frame_time_and_view() {
        assert_eq!(
            title(&status()),
            "Task 1: a unit cube - 16.7 ms - shaded - sdfc preview"
        );
        let s = Status {
            frame_ms: None,
            view: View::Steps,
            paused: true,
            ..status()
        };
        assert_eq!(
            title(&s),
            "Task 1: a unit cube - ... ms - step count - paused - sdfc preview"
        );
    }

    #[test]
    fn stale_shows_the_first_line_of_the_first_error_cut_short() {
        let s = Status {
            stale: Some("2:11: unknown name `Sphre`\nmore"),
            ..status()
        };
        assert!(title(&s).contains(" - STALE: 2:11: unknown name `Sphre` - sdfc preview"));
        let long = "é".repeat(500);
        let s = Status {
            stale: Some(&long),
            ..status()
        };
        let t = title(&s);
        assert!(t.contains("...") && t.chars().count() < 200, "{t}");
    }
}
