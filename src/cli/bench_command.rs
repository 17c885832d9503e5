//! `swarmsim bench`: throughput of the full pipeline and of the reference integrator.

/// Arguments of `swarmsim bench`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchArgs {
    /// Robots.
    #[arg(long, default_value_t = 10_000)]
    pub robots: usize,
}

/// Runs `swarmsim bench`.
pub fn bench_command(_args: &BenchArgs) -> Result<(), String> {
    Err("`swarmsim bench` is not available in this build yet".to_string())
}
