//! One module per subcommand; each calls one or two library entry points.

pub mod decode;
pub mod eval;
pub mod info;
pub mod process;
pub mod simulate;
pub mod trajectory;
