//! What the browser test needs besides the browser: the tools it runs, the site built
//! by the README's command, and a local server for it.
#![allow(dead_code)]

pub mod serve;
pub mod tools;
