//! The finger-mouse command line: synthetic clips, offline tracking, and the
//! evaluation tables of docs/results.md.
//!
//! ```text
//! finger-mouse synth (NAME | --scene NAME | --hand NAME [--thumb-tape blue|green]) --out clip.y4m [--truth truth.json] [--seed S] [--size WxH] [--stamp]
//! finger-mouse track --input clip.y4m [--init X,Y,W,H] [--method M] [--particles N] [--seed S]
//! finger-mouse eval [--scene NAME | --all | --split tune|report|seen [--facing]] [--seeds K] [--redetect]
//! finger-mouse eval-pointer [--seeds K]
//! finger-mouse eval-gestures [--split tune|report] [--seeds K]
//! finger-mouse gestures --input clip.y4m [--init X,Y,W,H] [--thumb-init X,Y,W,H] [--thumb-color C]
//! finger-mouse report [--only NAME,…] [--seeds K] [--file PATH]
//! ```
//!
//! One file per subcommand, each reading its own flags ([`flags`]) and
//! running. `--help` or `-h` prints the usage ([`usage`]): the whole of it
//! before a subcommand (or `help`), the subcommand's after one (or `help
//! COMMAND`), and exits with status 0. A usage error exits with status 2, its
//! message naming the word that was wrong and then the usage (the
//! subcommand's, when there is one); any other failure with status 1.

mod cli_error;
mod eval;
mod eval_gestures;
mod eval_keyboard;
mod eval_pointer;
mod eval_pointing;
mod flags;
mod gestures;
mod report;
mod synth;
mod track;
mod usage;
mod waypoints;

use cli_error::CliError;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut parser = lexopt::Parser::from_env();
    // The subcommand is the first word as typed, whatever it looks like
    // (`-h` and `--help` included).
    let Some(command) = parser.try_raw_args().and_then(|mut raw| raw.next()) else {
        eprint!("{}", usage::all());
        return ExitCode::from(2);
    };
    let command = command.to_string_lossy().into_owned();
    let result = match command.as_str() {
        "synth" => synth::run(&mut parser),
        "track" => track::run(&mut parser),
        "eval" => eval::run(&mut parser),
        "eval-pointer" => eval_pointer::run(&mut parser),
        "eval-gestures" => eval_gestures::run(&mut parser),
        "eval-keyboard" => eval_keyboard::run(&mut parser),
        "gestures" => gestures::run(&mut parser),
        "eval-pointing" => eval_pointing::run_command(&mut parser),
        "report" => report::run(&mut parser),
        "-h" | "--help" | "help" => return help(&mut parser),
        _ => return usage_error(&format!("unknown command '{command}'"), None),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Help) => {
            print!("{}", usage::of(&command).unwrap_or_else(usage::all));
            ExitCode::SUCCESS
        }
        Err(CliError::Usage(message)) => usage_error(&message, Some(&command)),
        Err(CliError::Run(e)) => {
            eprintln!("finger-mouse: {e}");
            ExitCode::FAILURE
        }
        Err(CliError::Input(message)) => {
            eprintln!("finger-mouse: {message}");
            ExitCode::FAILURE
        }
    }
}

/// `finger-mouse help [COMMAND]`: the whole usage, or the command's.
fn help(parser: &mut lexopt::Parser) -> ExitCode {
    let rest: Vec<String> = parser
        .try_raw_args()
        .map(|raw| raw.map(|w| w.to_string_lossy().into_owned()).collect())
        .unwrap_or_default();
    match rest.as_slice() {
        [] => {
            print!("{}", usage::all());
            ExitCode::SUCCESS
        }
        [command] => match usage::of(command) {
            Some(text) => {
                print!("{text}");
                ExitCode::SUCCESS
            }
            None => usage_error(&format!("help: unknown command '{command}'"), None),
        },
        [_, extra, ..] => usage_error(&format!("help: unexpected argument '{extra}'"), None),
    }
}

/// Prints `message` and the usage text (`command`'s, or the whole) to
/// stderr; exit status 2.
fn usage_error(message: &str, command: Option<&str>) -> ExitCode {
    let text = command.and_then(usage::of).unwrap_or_else(usage::all);
    eprintln!("finger-mouse: {message}\n\n{text}");
    ExitCode::from(2)
}
