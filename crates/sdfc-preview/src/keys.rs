//! The tick framework's hotkeys, mapped from winit keys to what they do.

use winit::keyboard::{Key, NamedKey};

/// A camera preset of the tick's framework.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// `1`: on the +Z axis.
    Front,
    /// `2`: on the +Y axis.
    Top,
    /// `3`: the angled view.
    Angled,
}

/// What a key press asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Move the camera to a preset.
    Camera(Preset),
    /// `R`: toggle shaded / step-count view.
    ToggleView,
    /// `S`: save a screenshot.
    Screenshot,
    /// `Space`: pause or resume time.
    TogglePause,
    /// `Esc`: quit.
    Quit,
}

/// The action of a pressed key, by the character it types (so `S` and `s` both save).
pub fn action(key: &Key) -> Option<Action> {
    match key {
        Key::Named(NamedKey::Escape) => Some(Action::Quit),
        Key::Named(NamedKey::Space) => Some(Action::TogglePause),
        Key::Character(c) => match c.as_str() {
            "1" => Some(Action::Camera(Preset::Front)),
            "2" => Some(Action::Camera(Preset::Top)),
            "3" => Some(Action::Camera(Preset::Angled)),
            "r" | "R" => Some(Action::ToggleView),
            "s" | "S" => Some(Action::Screenshot),
            " " => Some(Action::TogglePause),
            _ => None,
        },
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ch(s: &str) -> Key {
        Key::Character(s.into())
    }

    #[test]
    fn the_ticks_hotkeys() {
        assert_eq!(action(&ch("1")), Some(Action::Camera(Preset::Front)));
        assert_eq!(action(&ch("2")), Some(Action::Camera(Preset::Top)));
        assert_eq!(action(&ch("3")), Some(Action::Camera(Preset::Angled)));
        assert_eq!(action(&ch("r")), Some(Action::ToggleView));
        assert_eq!(action(&ch("R")), Some(Action::ToggleView));
        assert_eq!(action(&ch("s")), Some(Action::Screenshot));
        assert_eq!(action(&ch("S")), Some(Action::Screenshot));
        assert_eq!(
            action(&Key::Named(NamedKey::Space)),
            Some(Action::TogglePause)
        );
        assert_eq!(action(&Key::Named(NamedKey::Escape)), Some(Action::Quit));
    }

    #[test]
    fn other_keys_do_nothing() {
        assert_eq!(action(&ch("4")), None);
        assert_eq!(action(&ch("q")), None);
        assert_eq!(action(&Key::Named(NamedKey::Enter)), None);
    }
}
