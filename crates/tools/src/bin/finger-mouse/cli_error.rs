//! [`CliError`]: why a subcommand stopped.

use finger_mouse::Error;

/// Why a subcommand stopped: its usage was asked for (`--help`, `-h`: exit
/// status 0), the command line was wrong (exit status 2, with the usage
/// text) or the work failed (exit status 1).
#[derive(Debug)]
pub enum CliError {
    /// `--help` or `-h`: the subcommand's usage, and nothing else done.
    Help,
    /// The command line was wrong; the message says how.
    Usage(String),
    /// Reading, writing, rendering or tracking failed.
    Run(Error),
    /// The input holds nothing the command can work on; the message says
    /// what and what to give instead.
    Input(String),
}

impl CliError {
    /// A usage error with `message`.
    pub fn usage(message: impl Into<String>) -> Self {
        CliError::Usage(message.into())
    }
}

impl From<Error> for CliError {
    fn from(e: Error) -> Self {
        CliError::Run(e)
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::Run(e.into())
    }
}
