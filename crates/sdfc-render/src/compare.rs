//! Image comparison with a tolerance, never byte for byte across renderers.

/// How two images differ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Difference {
    /// Fraction of pixels with some channel differing by more than 0.1.
    pub fraction_over: f64,
    /// Mean absolute channel difference, 0..1.
    pub mean: f64,
}

impl Difference {
    /// The tolerance sdfc's image tests use: at most 2% of pixels differ by more than 0.1,
    /// and the mean difference is at most 0.01.
    pub fn within_tolerance(&self) -> bool {
        self.fraction_over <= 0.02 && self.mean <= 0.01
    }
}

/// Compares two RGBA8 images of the same size (alpha ignored).
pub fn compare(a: &[u8], b: &[u8]) -> Difference {
    assert_eq!(a.len(), b.len(), "images of different sizes");
    let pixels = a.len() / 4;
    let mut over = 0usize;
    let mut sum = 0u64;
    for (pa, pb) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let mut worst = 0u8;
        for c in 0..3 {
            let d = pa[c].abs_diff(pb[c]);
            worst = worst.max(d);
            sum += d as u64;
        }
        if worst as f64 > 0.1 * 255.0 {
            over += 1;
        }
    }
    Difference {
        fraction_over: over as f64 / pixels.max(1) as f64,
        mean: sum as f64 / (pixels.max(1) * 3) as f64 / 255.0,
    }
}
