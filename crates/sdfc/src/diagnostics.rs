//! Reports errors once, at the edge: scene diagnostics as the library renders them
//! (rustc-style, file:line:column), coloured only where the environment allows.

use codespan_reporting::term::termcolor::ColorChoice;
use sdfc::Style;
use std::io::IsTerminal;

/// Everything that can make a command fail.
#[derive(Debug)]
pub enum Failure {
    /// A scene that could not be loaded or compiled (its diagnostics), or rendered.
    Sdfc(Box<sdfc::Error>),
    /// A problem that is not about a scene's text (bad output path, stdin line, compiler bug).
    Plain(String),
}

impl From<sdfc::Error> for Failure {
    fn from(e: sdfc::Error) -> Failure {
        Failure::Sdfc(Box::new(e))
    }
}

impl Failure {
    /// Prints the failure to standard error.
    pub fn report(&self) {
        eprint!("{}", self.render());
    }

    /// The failure as [`Failure::report`] prints it, ending with a newline.
    pub fn render(&self) -> String {
        match self {
            Failure::Sdfc(e) => match e.diagnostics() {
                Some(d) => d.render(style()),
                None => format!("error: {e}\n"),
            },
            Failure::Plain(msg) => format!("error: {msg}\n"),
        }
    }

    /// The first problem on one line: `line:col: message` for a scene's text, else the
    /// first line of the message.
    pub fn summary(&self) -> String {
        let text = match self {
            Failure::Sdfc(e) => match e.diagnostics() {
                Some(d) => match d.list().first() {
                    Some(first) => {
                        let (line, col) = d.line_col(first);
                        return format!("{line}:{col}: {}", first.message);
                    }
                    None => d.to_string(),
                },
                None => e.to_string(),
            },
            Failure::Plain(msg) => msg.clone(),
        };
        text.lines().next().unwrap_or_default().to_string()
    }
}

/// How diagnostics on standard error are written, from [`color_choice`].
fn style() -> Style {
    match color_choice() {
        ColorChoice::Always | ColorChoice::AlwaysAnsi => Style::Ansi,
        // Auto still honours TERM=dumb.
        ColorChoice::Auto if std::env::var_os("TERM").is_none_or(|t| t != "dumb") => Style::Ansi,
        _ => Style::Plain,
    }
}

/// Whether diagnostics on standard error are coloured: `NO_COLOR` (any non-empty value) turns
/// colour off, else `CLICOLOR_FORCE` (non-empty and not `0`) turns it on, else colour only
/// when standard error is a terminal, so `2> file` gets plain text.
fn color_choice() -> ColorChoice {
    let set = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty());
    choose_color(
        set("NO_COLOR").is_some(),
        set("CLICOLOR_FORCE").is_some_and(|v| v != "0"),
        std::io::stderr().is_terminal(),
    )
}

/// [`color_choice`]'s rule, apart from the environment so it can be tested.
fn choose_color(no_color: bool, force: bool, terminal: bool) -> ColorChoice {
    if no_color {
        ColorChoice::Never
    } else if force {
        ColorChoice::Always
    } else if terminal {
        ColorChoice::Auto
    } else {
        ColorChoice::Never
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_only_on_a_terminal_unless_the_environment_says_otherwise() {
        // (NO_COLOR set, CLICOLOR_FORCE set, stderr a terminal) → choice
        let cases = [
            ((false, false, true), ColorChoice::Auto),
            ((false, false, false), ColorChoice::Never),
            ((false, true, false), ColorChoice::Always),
            ((true, false, true), ColorChoice::Never),
            ((true, true, true), ColorChoice::Never),
        ];
        for ((no_color, force, terminal), want) in cases {
            assert_eq!(
                choose_color(no_color, force, terminal),
                want,
                "NO_COLOR={no_color} CLICOLOR_FORCE={force} terminal={terminal}"
            );
        }
    }
}
