//! What build.rs does with the GLSL, on small inputs: a compile error names the file, the line and
//! the permutation's defines; a missing compiler says what to install; stripping leaves no debug
//! instruction and keeps every other one; identical modules are stored once.

#[path = "../build/compiler.rs"]
#[allow(dead_code)]
mod compiler;
#[path = "../build/spirv.rs"]
#[allow(dead_code)]
mod spirv;

use compiler::{Compiler, Job, Stage};
use std::path::{Path, PathBuf};

/// A crate-like folder with `glsl/NAME` holding `source`, in the test's own temporary folder.
fn glsl_root(test: &str, name: &str, source: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("shader-build")
        .join(test);
    std::fs::create_dir_all(root.join("glsl/include")).unwrap();
    std::fs::write(root.join("glsl").join(name), source).unwrap();
    root
}

fn glslc() -> Compiler {
    Compiler::find().expect("the build found a GLSL compiler, so the test does")
}

const GOOD: &str = "#version 450\nlayout(location = 0) out vec4 colour;\n\
    void main() {\n#ifdef RED\n    colour = vec4(1, 0, 0, 1);\n#else\n    colour = vec4(0, 1, 0, 1);\n#endif\n}\n";

#[test]
fn a_compile_error_names_the_file_the_line_and_the_defines() {
    let source = "#version 450\nvoid main() {\n    float x = undeclared;\n}\n";
    let root = glsl_root("error", "broken.frag", source);
    let jobs = [Job::new(
        "broken.frag",
        Stage::Fragment,
        vec!["TECH_POM", "SELF_SHADOW"],
    )];
    let message = match glslc().compile_all(&root, &root.join("generated"), &jobs) {
        Ok(_) => panic!("a shader with an undeclared name compiled"),
        Err(message) => message,
    };
    assert!(message.contains("glsl/broken.frag"), "{message}");
    assert!(message.contains(":3:"), "the line: {message}");
    assert!(
        message.contains("[TECH_POM SELF_SHADOW]"),
        "the defines: {message}"
    );
    assert!(
        message.contains("undeclared"),
        "the compiler's own words: {message}"
    );
}

#[test]
#[cfg(not(feature = "shaderc-from-source"))]
fn a_missing_compiler_says_what_to_install() {
    let root = glsl_root("missing", "good.frag", GOOD);
    let missing = Compiler::Glslc(PathBuf::from("/nonexistent/glslc"));
    let jobs = [Job::new("good.frag", Stage::Fragment, vec![])];
    let message = match missing.compile_all(&root, &root.join("generated"), &jobs) {
        Ok(_) => panic!("a compiler that does not exist compiled"),
        Err(message) => message,
    };
    assert!(message.contains("apt install glslc"), "{message}");
    assert!(message.contains("shaderc-from-source"), "{message}");
}

/// The opcodes of a module's instructions, in order.
fn opcodes(module: &[u8]) -> Vec<u32> {
    let words: Vec<u32> = module
        .chunks_exact(4)
        .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
        .collect();
    let mut ops = Vec::new();
    let mut at = 5;
    while at < words.len() {
        ops.push(words[at] & 0xffff);
        at += (words[at] >> 16) as usize;
    }
    ops
}

#[test]
fn stripping_drops_the_debug_instructions_only() {
    let root = glsl_root("strip", "good.frag", GOOD);
    let jobs = [
        Job::new("good.frag", Stage::Fragment, vec!["RED"]),
        Job::new("good.frag", Stage::Fragment, vec![]),
        Job::new("good.frag", Stage::Fragment, vec!["RED"]),
    ];
    let modules = glslc()
        .compile_all(&root, &root.join("generated"), &jobs)
        .expect("the shader compiles");
    let full = &modules[0].spirv;
    let stripped = spirv::strip_debug(full, "good.frag [RED]");
    let debug = |op: &u32| spirv::DEBUG_OPCODES.contains(op);
    assert!(
        opcodes(full).iter().any(debug),
        "glslc writes OpName and OpSource"
    );
    assert!(!opcodes(&stripped).iter().any(debug));
    let kept: Vec<u32> = opcodes(full).into_iter().filter(|op| !debug(op)).collect();
    assert_eq!(
        opcodes(&stripped),
        kept,
        "every other instruction, in order"
    );
    assert_eq!(stripped[..20], full[..20], "the header");

    let store = spirv::Store::new(
        modules
            .iter()
            .map(|m| spirv::strip_debug(&m.spirv, "good.frag")),
    );
    assert_eq!(
        store.name_of(0),
        store.name_of(2),
        "the same defines: one module"
    );
    assert_ne!(
        store.name_of(0),
        store.name_of(1),
        "other defines: another module"
    );
}
