//! "Did you mean ...?" suggestions by edit distance.

/// The candidate closest to `word`, if it is close enough to be a plausible typo.
pub fn did_you_mean<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let lower = word.to_lowercase();
    candidates
        .iter()
        .map(|c| (levenshtein(&lower, &c.to_lowercase()), *c))
        .filter(|&(d, c)| {
            let c = c.to_lowercase();
            let prefix = lower.len() >= 3
                && (c.starts_with(&lower) || lower.starts_with(&c) || subsequence(&lower, &c));
            prefix || d <= (c.len().max(lower.len()) / 3).max(1)
        })
        .min_by_key(|&(d, c)| (d, c))
        .map(|(_, c)| c)
}

/// Whether `short`'s characters appear in `long` in order (an abbreviation such as `objs`).
fn subsequence(short: &str, long: &str) -> bool {
    let mut it = long.chars();
    short.chars().all(|c| it.any(|l| l == c))
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::did_you_mean;

    #[test]
    fn suggests_close_names_only() {
        let names = ["Sphere", "Box", "Torus", "SmoothUnion"];
        assert_eq!(did_you_mean("Sphre", &names), Some("Sphere"));
        assert_eq!(did_you_mean("sphere", &names), Some("Sphere"));
        assert_eq!(did_you_mean("smoothunion", &names), Some("SmoothUnion"));
        assert_eq!(did_you_mean("Teapot", &names), None);
    }
}
