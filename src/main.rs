//! The `ambler` command.

mod cli;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    // Die quietly like other Unix tools when the reader of our output goes away
    // (`ambler cycle simplest | head`), instead of panicking on a broken pipe.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // the verb that moved under `ambler human`
    if std::env::args().nth(1).as_deref() == Some("seven-link") {
        eprintln!("error: `ambler seven-link` is now `ambler human seven-link`");
        return ExitCode::from(2);
    }
    let args = cli::Cli::parse();
    match run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

/// Run the command with every file it writes in one transaction: all of them are put in
/// place when it succeeds (standard output included), none when anything fails.
fn run(args: cli::Cli) -> anyhow::Result<()> {
    cli::require_stdout()?;
    let files = ambler::io::Transaction::begin();
    cli::run(args)?;
    cli::finish_stdout()?;
    files.commit()?;
    Ok(())
}
