//! The `eulerlab` program: parses the command line and hands it to the library.

use clap::Parser;
use clap::error::ErrorKind;
use eulerlab::cli::{Cli, run};
use std::process::ExitCode;

fn main() -> ExitCode {
    let parsed = Cli::try_parse();
    if parsed.as_ref().is_ok_and(Cli::draws_raster_images) {
        eulerlab::huge_pages::restart_with_huge_pages();
    }
    quiet_vulkan_device_select();
    // SAFETY: first thing in main after parsing, before any other thread exists.
    unsafe { eulerlab::render::vulkan_drivers::open_only_the_software_driver_without_a_gpu() };
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            return match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    ExitCode::SUCCESS
                }
                _ => {
                    eprintln!("eulerlab: error: {}", eulerlab::cli::one_line(&e));
                    ExitCode::from(2)
                }
            };
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("eulerlab: error: {:#}", failure.error);
            ExitCode::from(failure.code)
        }
    }
}

/// Mesa's Vulkan device-select layer probes for a Wayland display and prints an error line
/// on stderr where there is none (a headless server). It only chooses between several GPUs,
/// which a figure does not need, so it is switched off unless the user set it.
fn quiet_vulkan_device_select() {
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: called first thing in main, before any other thread exists.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
