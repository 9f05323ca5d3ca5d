//! sdfc-ir
