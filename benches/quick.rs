//! `cargo bench --profile dev --bench quick`: the quick benchmark (`tmtechs bench --quick`) through
//! the library, printing its table. (`--profile dev` reuses the one build profile the project uses;
//! a plain `cargo bench` works too but builds everything again for the release profile.)

fn main() {
    let out = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("tmtechs-bench-quick");
    let device = match tmtechs::gpu::open(false, std::env::var("TMTECHS_DEVICE").ok().as_deref()) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("quick bench: {e}");
            std::process::exit(1);
        }
    };
    match tmtechs::bench::benchmark(
        &device,
        &tmtechs::bench::run::BenchConfig::quick(out.clone()),
    ) {
        Ok(report) => {
            print!("{}", report.table());
            println!("wrote {} in {:.1} s", out.display(), report.wall_seconds);
        }
        Err(e) => {
            eprintln!("quick bench: {e}");
            std::process::exit(1);
        }
    }
}
