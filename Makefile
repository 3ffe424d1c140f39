# The two commands of README.md. Both install what is missing first (scripts/setup.sh).
# One cargo profile (dev, optimised in Cargo.toml) serves clippy, tests and the binary: shaderc's
# C++ build costs ~10 minutes per profile directory.

.PHONY: setup bench test lint

setup:
	./scripts/setup.sh

# The main job: today every technique rendered on the built-in default scene, with its GPU time.
bench: setup
	cargo build
	mkdir -p target/tmtechs-render
	for t in $$(./target/debug/tmtechs list techniques | cut -d' ' -f1); do \
		./target/debug/tmtechs render --technique $$t --out target/tmtechs-render/$$t.png || exit 1; \
	done

# Every test, on lavapipe with the validation layer on.
test: setup
	cargo test

lint: setup
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
