//! sdfc-codegen
