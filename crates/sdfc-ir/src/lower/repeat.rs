//! Repetition: which neighbouring cells must be evaluated, and the rule that needs the
//! field's bounds, that the repeated shape fits its cell.

use super::{Lowerer, value_error};
use crate::bounds::Bounds;
use crate::expr::V3;
use crate::node::N;
use sdfc_scene::{Diagnostic, Span};

impl Lowerer<'_> {
    /// The repeated axes on which `child` is not mirror-symmetric, where repetition must
    /// evaluate the neighbouring cell too.
    pub(super) fn near(&self, child: N, repeated: [bool; 3]) -> [bool; 3] {
        let mut sym = crate::symmetry::Symmetry::new(&self.graph, &self.pool);
        [0, 1, 2].map(|i| repeated[i] && !sym.about(child, i))
    }

    /// Repetition is a valid bound only if the child stays inside its cell on repeated axes
    /// (the checker kept every repeated period above 0 at all times).
    pub(super) fn fits_cell(
        &mut self,
        child: N,
        period: V3,
        count: Option<[u32; 3]>,
        period_span: Span,
        span: Span,
    ) -> Result<(), Diagnostic> {
        let b = Bounds::new(&self.graph, &self.pool).of(child);
        for i in 0..3 {
            let repeated = match count {
                Some(c) => c[i] > 1,
                None => !self.pool.known_is(period[i], 0.0),
            };
            if !repeated {
                continue;
            }
            let axis = ["x", "y", "z"][i];
            let half = 0.5 * self.pool.range(period[i]).lo;
            let reach = b.reach(i);
            if !reach.is_finite() {
                return Err(value_error(
                    span,
                    format!("cannot repeat an unbounded shape along {axis}"),
                )
                .with_label("the repeated shape is infinite along this axis")
                .with_help(format!(
                    "set the {axis} period to 0, or repeat a bounded shape"
                )));
            }
            if reach > half * (1.0 + 1e-4) {
                return Err(value_error(period_span, format!("the shape reaches {reach} from its centre along {axis}, beyond half the period ({half})"))
                    .with_label("the cell is too small for the shape")
                    .with_help(format!("use a period of at least {} on {axis}, or union several repetitions with offsets", 2.0 * reach)));
            }
        }
        Ok(())
    }
}
