//! The `splinefig` command. Everything it does is the library's `cli` module (the Python
//! wheel's `splinefig` command runs the same code).

/// mimalloc (Cargo.toml says why).
#[cfg(feature = "mimalloc")]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(splinefig::cli::run_args(std::env::args_os()))
}
