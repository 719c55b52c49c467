//! The command line: clap definitions, and the dispatch of each subcommand to the library.

use crate::convert::ConvertReport;
use crate::math::Sequence;
use crate::rotation_input::{AngleUnit, RotationArgs};
use clap::{Args, Parser, Subcommand};

/// A failure and the exit status it earns: 2 for bad usage or input, 1 for anything else.
#[derive(Debug)]
pub struct Failure {
    pub code: u8,
    pub error: anyhow::Error,
}

impl Failure {
    /// Bad usage or input (exit status 2).
    pub fn input(error: impl Into<anyhow::Error>) -> Failure {
        Failure {
            code: 2,
            error: error.into(),
        }
    }

    /// The program could not do what was asked (exit status 1).
    pub fn failed(error: impl Into<anyhow::Error>) -> Failure {
        Failure {
            code: 1,
            error: error.into(),
        }
    }
}

#[derive(Debug, Parser)]
#[command(
    name = "eulerlab",
    version,
    about = "3D rotations as taught in ME/SE 740, lecture 9: Euler angles, Tait–Bryan angles, Euler's theorem",
    long_about = None
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print one rotation in every representation: matrix, ZYZ, ZYX, axis-angle, quaternion, Q
    Convert(ConvertArgs),
}

#[derive(Debug, Args)]
pub struct ConvertArgs {
    #[command(flatten)]
    pub rotation: RotationArgs,
    /// Print exactly one JSON object on stdout, numbers at full precision
    #[arg(long)]
    pub json: bool,
    /// Angles are in radians, in and out (default: degrees)
    #[arg(long)]
    pub radians: bool,
    /// Also decompose into this convention (repeatable), e.g. ZXZ (intrinsic) or zxz (extrinsic)
    #[arg(long = "sequence", value_name = "SEQ")]
    pub sequences: Vec<Sequence>,
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Some(Command::Convert(args)) => convert(&args),
        None => Err(Failure::input(anyhow::anyhow!(
            "no command given: try 'eulerlab convert --zyz 30,45,60' or 'eulerlab --help'"
        ))),
    }
}

fn warn(message: &str) {
    eprintln!("eulerlab: warning: {message}");
}

fn convert(args: &ConvertArgs) -> Result<(), Failure> {
    let unit = AngleUnit::from_radians_flag(args.radians);
    let resolved = args
        .rotation
        .resolve_required(unit)
        .map_err(Failure::input)?;
    resolved.warnings.iter().for_each(|w| warn(w));
    let report = ConvertReport::new(&resolved.matrix, unit, &args.sequences);
    report.notes().iter().for_each(|n| warn(n));
    if args.json {
        println!("{}", report.to_json());
    } else {
        print!("{}", report.to_text());
    }
    Ok(())
}
