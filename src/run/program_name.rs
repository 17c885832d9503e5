//! The name the running program goes by, for hints such as `<program> run --resume DIR`:
//! a binary built on [`main_with`](crate::cli::main_with) is not called `swarmsim`.

use std::sync::OnceLock;

static NAME: OnceLock<String> = OnceLock::new();

/// Sets the program's name for hints; the first call wins. Returns whether it was set.
pub fn set_program_name(name: &str) -> bool {
    NAME.set(name.to_string()).is_ok()
}

/// The name set by [`set_program_name`], else the file name of `argv[0]`, else
/// `swarmsim`.
pub fn program_name() -> &'static str {
    NAME.get_or_init(|| {
        std::env::args_os()
            .next()
            .and_then(|arg| {
                std::path::Path::new(&arg)
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
            })
            .filter(|n| !n.is_empty())
            .unwrap_or_else(|| "swarmsim".to_string())
    })
}
