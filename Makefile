# The two commands of README.md. Both install what is missing first (scripts/setup.sh).
# One cargo profile (dev, optimised in Cargo.toml) serves clippy, tests, the benchmark and the
# binary, so the dependencies build once.

.PHONY: setup bench test lint results

setup:
	./scripts/setup.sh

# The main job: the benchmark on the built-in default scene, into target/tmtechs-bench/.
bench: setup
	cargo run -- bench

# Every test, on lavapipe with the validation layer on.
test: setup
	./scripts/test.sh

lint: setup
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings

# The measurement tables of docs/results/, each stamped with commit, device, driver and command.
results: setup
	./scripts/results.sh
