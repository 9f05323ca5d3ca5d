//! The ray-marching accelerations: one typed value, and the comma-separated words of
//! `--accel` that name it, parsed and printed here so every caller shares one spelling.

use std::fmt;
use std::str::FromStr;

/// Which accelerations rendering uses. Each keeps the picture (tested against the naive
/// marcher); [`Accel::naive`] turns them all off, which is the benchmarks' yardstick.
///
/// It is written as a comma-separated list of words (`clip,relax,tetra,shadow`), which
/// [`FromStr`] reads and [`fmt::Display`] writes back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accel {
    /// Large unions become a bounding-volume hierarchy, and union children whose bounding
    /// box is farther than the best distance so far are skipped.
    pub bounds: bool,
    /// Rays march only between entering and leaving the scene's bound.
    pub clip: bool,
    /// Over-relaxed sphere tracing whose step factor, estimated per step, is at most this
    /// (1 = off).
    pub relax: f32,
    /// The hit threshold grows with distance, `cone · t · tan(fov/2) / height` (0 = off).
    pub cone: f32,
    /// Normals from four tetrahedral samples instead of six central differences.
    pub tetra: bool,
    /// Shadow rays stop at the scene's bound and as soon as they are fully dark.
    pub shadow_exit: bool,
    /// Large unions of instances are evaluated through a baked grid of cell lists.
    pub grid: bool,
}

/// The pixel-cone factor `cone` means. Off by default: on the ground planes and
/// repetitions of the tasks it moves grazing hits enough to change the picture.
pub const DEFAULT_CONE: f32 = 0.5;

/// The largest step factor `relax` means without a value.
pub const DEFAULT_RELAX: f32 = 2.0;

/// What one word of a list does to the set read so far.
type TurnOn = fn(&mut Accel);

/// The words of an acceleration list, each with the one acceleration it turns on, in the
/// order [`fmt::Display`] writes them.
const WORDS: [(&str, TurnOn); 7] = [
    ("bounds", |a| a.bounds = true),
    ("clip", |a| a.clip = true),
    ("cone", |a| a.cone = DEFAULT_CONE),
    ("relax", |a| a.relax = DEFAULT_RELAX),
    ("tetra", |a| a.tetra = true),
    ("shadow", |a| a.shadow_exit = true),
    ("grid", |a| a.grid = true),
];

impl Accel {
    /// Plain sphere tracing with a fixed epsilon, every node evaluated: what a person writes
    /// from the tick.
    pub fn naive() -> Accel {
        Accel {
            bounds: false,
            clip: false,
            relax: 1.0,
            cone: 0.0,
            tetra: false,
            shadow_exit: false,
            grid: false,
        }
    }

    /// Every acceleration, at its default strength (`all`).
    pub fn all() -> Accel {
        let mut a = Accel::naive();
        for (_, turn_on) in WORDS {
            turn_on(&mut a);
        }
        a
    }

    /// Whether any acceleration is on.
    pub fn any(&self) -> bool {
        *self != Accel::naive()
    }

    /// Whether rays march with the prelude's `@fast` variant (span, planes, relaxation, cone).
    pub fn fast_march(&self) -> bool {
        self.clip || self.cone > 0.0 || self.relax > 1.0
    }
}

/// The default set: ray clipping with exact planes, verified over-relaxation, tetrahedral
/// normals, shadow-ray exits and baked grids (for unions of 100 or more spheres, or of 400
/// or more instances with boxes among them, where they are never slower than the flat code
/// on lavapipe). The pixel cone changes the picture on the tasks, and the
/// bounding-volume hierarchy is faster on the CPU renderer but slower on lavapipe (see
/// docs/performance.md): each is opt-in with `--accel`.
impl Default for Accel {
    fn default() -> Accel {
        Accel {
            clip: true,
            relax: DEFAULT_RELAX,
            tetra: true,
            shadow_exit: true,
            grid: true,
            ..Accel::naive()
        }
    }
}

/// Why an acceleration list could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum AccelError {
    /// A word that names no acceleration.
    #[error("unknown acceleration `{0}`; expected {list}", list = expected())]
    Unknown(String),
    /// `relax=F` with an F that is not a number from 1 to 2.
    #[error("`{0}`: the relaxation factor must be a number from 1 to 2")]
    Relax(String),
    /// `cone=F` with an F that is not a number above 0 and at most 4.
    #[error("`{0}`: the pixel-cone factor must be a number above 0 and at most 4")]
    Cone(String),
}

/// The valid words, for the error message: `bounds, clip, ..., all or none`.
fn expected() -> String {
    let mut words: Vec<&str> = WORDS.iter().map(|(w, _)| *w).collect();
    let relax = words
        .iter()
        .position(|w| *w == "relax")
        .map_or(0, |i| i + 1);
    words.insert(relax, "relax=F");
    let cone = words.iter().position(|w| *w == "cone").map_or(0, |i| i + 1);
    words.insert(cone, "cone=F");
    format!("{}, all or none", words.join(", "))
}

/// Reads a comma-separated list: the words of `WORDS`, `relax=F` (F from 1 to 2), `cone=F`
/// (F above 0 and at most 4), `all` and `none` (which reset the set so far); spaces around words and empty words are ignored,
/// so an empty list is [`Accel::naive`].
impl FromStr for Accel {
    type Err = AccelError;

    fn from_str(list: &str) -> Result<Accel, AccelError> {
        let mut a = Accel::naive();
        for word in list.split(',').map(str::trim).filter(|w| !w.is_empty()) {
            match word {
                "none" => a = Accel::naive(),
                "all" => a = Accel::all(),
                w => match WORDS.iter().find(|(name, _)| *name == w) {
                    Some((_, turn_on)) => turn_on(&mut a),
                    None => {
                        if let Some(f) = w.strip_prefix("relax=") {
                            match f.parse::<f32>() {
                                Ok(f) if (1.0..=2.0).contains(&f) => a.relax = f,
                                _ => return Err(AccelError::Relax(w.to_string())),
                            }
                        } else if let Some(f) = w.strip_prefix("cone=") {
                            match f.parse::<f32>() {
                                Ok(f) if f > 0.0 && f <= 4.0 => a.cone = f,
                                _ => return Err(AccelError::Cone(w.to_string())),
                            }
                        } else {
                            return Err(AccelError::Unknown(w.to_string()));
                        }
                    }
                },
            }
        }
        Ok(a)
    }
}

/// Writes the list that reads back as this set (`none` when every acceleration is off); a
/// relaxation other than `relax`'s is written `relax=F`, and a pixel cone other than
/// `cone`'s `cone=F`.
impl fmt::Display for Accel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut words = vec![];
        let flags = [
            ("bounds", self.bounds),
            ("clip", self.clip),
            ("tetra", self.tetra),
            ("shadow", self.shadow_exit),
            ("grid", self.grid),
        ];
        for (name, _) in WORDS {
            let word = match name {
                "cone" if self.cone == DEFAULT_CONE => name.to_string(),
                "cone" if self.cone > 0.0 => format!("cone={}", self.cone),
                "relax" if self.relax == DEFAULT_RELAX => name.to_string(),
                "relax" if self.relax > 1.0 => format!("relax={}", self.relax),
                _ if flags.contains(&(name, true)) => name.to_string(),
                _ => continue,
            };
            words.push(word);
        }
        if words.is_empty() {
            f.write_str("none")
        } else {
            f.write_str(&words.join(","))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `list` reads as `expected`.
    fn check(list: &str, expected: Accel) {
        assert_eq!(list.parse::<Accel>(), Ok(expected), "`{list}`");
    }

    /// `list` is refused with a message containing `needle`.
    fn refused(list: &str, needle: &str) {
        let e = list.parse::<Accel>().expect_err(list).to_string();
        assert!(e.contains(needle), "`{list}`: {e}");
    }

    /// The naive set with `change` made to it.
    fn naive_with(change: impl FnOnce(&mut Accel)) -> Accel {
        let mut a = Accel::naive();
        change(&mut a);
        a
    }

    #[test]
    fn lists_read_as_sets() {
        check("", Accel::naive());
        check("none", Accel::naive());
        check("clip,relax,tetra,shadow,grid", Accel::default());
        check(" clip ,relax, tetra,,shadow ,grid", Accel::default());
        check("bounds", naive_with(|a| a.bounds = true));
        check("cone", naive_with(|a| a.cone = DEFAULT_CONE));
        check("relax", naive_with(|a| a.relax = DEFAULT_RELAX));
        check("relax=1.25", naive_with(|a| a.relax = 1.25));
        check("relax=2", naive_with(|a| a.relax = 2.0));
        check("cone=0.25", naive_with(|a| a.cone = 0.25));
        check("cone=4", naive_with(|a| a.cone = 4.0));
        check("shadow", naive_with(|a| a.shadow_exit = true));
        check("grid", naive_with(|a| a.grid = true));
        check(
            "clip,relax,tetra,shadow",
            Accel {
                grid: false,
                ..Accel::default()
            },
        );
        // `all` and `none` reset what came before; later words add to them.
        check("clip,none,tetra", naive_with(|a| a.tetra = true));
        check("none,all", Accel::all());
        let every = Accel {
            bounds: true,
            clip: true,
            relax: DEFAULT_RELAX,
            cone: DEFAULT_CONE,
            tetra: true,
            shadow_exit: true,
            grid: true,
        };
        check("all", every);
    }

    #[test]
    fn bad_words_name_the_valid_ones() {
        refused(
            "warp",
            "unknown acceleration `warp`; expected bounds, clip, cone, cone=F, relax, relax=F, tetra, shadow, grid, all or none",
        );
        refused("clip,Clip", "unknown acceleration `Clip`");
        refused(
            "relax=3",
            "`relax=3`: the relaxation factor must be a number from 1 to 2",
        );
        refused("relax=0.5", "from 1 to 2");
        refused("relax=fast", "from 1 to 2");
        refused("relax=NaN", "from 1 to 2");
        refused(
            "cone=0",
            "`cone=0`: the pixel-cone factor must be a number above 0 and at most 4",
        );
        refused("cone=5", "above 0 and at most 4");
        refused("cone=-1", "above 0 and at most 4");
        refused("cone=NaN", "above 0 and at most 4");
        refused("cone=wide", "above 0 and at most 4");
    }

    #[test]
    fn written_lists_read_back() {
        for list in [
            "none",
            "clip,relax,tetra,shadow",
            "bounds,clip,tetra,shadow",
            "bounds,clip,cone,relax,tetra,shadow",
            "relax=1.25",
            "cone,shadow",
            "clip,cone=0.25",
            "clip,tetra,shadow,grid",
        ] {
            let a: Accel = list.parse().unwrap();
            assert_eq!(a.to_string(), list);
            assert_eq!(a.to_string().parse::<Accel>(), Ok(a));
        }
        assert_eq!(
            Accel::all().to_string(),
            "bounds,clip,cone,relax,tetra,shadow,grid"
        );
        assert_eq!(naive_with(|a| a.cone = 0.25).to_string(), "cone=0.25");
    }
}
