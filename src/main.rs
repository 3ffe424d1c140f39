//! The command line (docs/architecture.md, section 8): parses with `tmtechs::cli`, runs the command,
//! prints one line per failure and exits non-zero.

use clap::Parser;

/// Counts the Rust heap's bytes for the viewer's memory log (`view --memory-log`).
#[global_allocator]
static ALLOCATOR: tmtechs::heap::CountingAllocator = tmtechs::heap::CountingAllocator;

fn main() {
    let cli = tmtechs::cli::Cli::parse();
    if let Err(e) = tmtechs::cli::run(cli) {
        eprintln!("tmtechs: {}", one_line(&e));
        std::process::exit(1);
    }
}

/// The error and its causes on one line.
fn one_line(e: &anyhow::Error) -> String {
    e.chain()
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(": ")
}
