//! What of the compiled SPIR-V ships: the debug instructions are stripped (names, source text, line
//! numbers: nothing the driver runs) and identical modules are stored once.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

/// The debug instructions' opcodes (SPIR-V specification, section 3.49.2 "Debug Instructions").
pub const DEBUG_OPCODES: [u32; 9] = [
    2,   // OpSourceContinued
    3,   // OpSource
    4,   // OpSourceExtension
    5,   // OpName
    6,   // OpMemberName
    7,   // OpString
    8,   // OpLine
    317, // OpNoLine
    330, // OpModuleProcessed
];

/// The module without its debug instructions; the header and every other instruction unchanged.
/// `name` (the GLSL file and defines) names the module if the compiler's output is not SPIR-V.
pub fn strip_debug(module: &[u8], name: &str) -> Vec<u8> {
    assert!(
        module.len().is_multiple_of(4) && module.len() >= 20,
        "{name}: the compiler's output is not whole SPIR-V words"
    );
    let words: Vec<u32> = module
        .chunks_exact(4)
        .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]))
        .collect();
    assert_eq!(words[0], 0x0723_0203, "{name}: no SPIR-V magic number");
    let mut kept = words[..5].to_vec();
    let mut at = 5;
    while at < words.len() {
        let count = (words[at] >> 16) as usize;
        let opcode = words[at] & 0xffff;
        assert!(
            count > 0 && at + count <= words.len(),
            "{name}: a SPIR-V instruction runs past the module"
        );
        if !DEBUG_OPCODES.contains(&opcode) {
            kept.extend_from_slice(&words[at..at + count]);
        }
        at += count;
    }
    kept.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// The distinct modules, and for each job the index of its module.
pub struct Store {
    distinct: Vec<Vec<u8>>,
    of_job: Vec<usize>,
}

impl Store {
    pub fn new(modules: impl Iterator<Item = Vec<u8>>) -> Store {
        let mut index: HashMap<Vec<u8>, usize> = HashMap::new();
        let mut distinct = Vec::new();
        let mut of_job = Vec::new();
        for module in modules {
            let next = distinct.len();
            let at = *index.entry(module.clone()).or_insert(next);
            if at == next {
                distinct.push(module);
            }
            of_job.push(at);
        }
        Store { distinct, of_job }
    }

    /// Writes `spv/N.spv` for each distinct module into `out`.
    pub fn write(&self, out: &Path) -> std::io::Result<()> {
        let dir = out.join("spv");
        std::fs::create_dir_all(&dir)?;
        for (i, module) in self.distinct.iter().enumerate() {
            std::fs::write(dir.join(format!("{i}.spv")), module)?;
        }
        Ok(())
    }

    /// The static that holds job `job`'s module.
    pub fn name_of(&self, job: usize) -> String {
        format!("SPV_{}", self.of_job[job])
    }

    /// One static per distinct module (a static, not a constant: a library's metadata carries
    /// every constant's value for its dependents, and the modules would be in it), and the count
    /// and bytes they come to.
    pub fn statics(&self) -> String {
        let bytes: usize = self.distinct.iter().map(Vec::len).sum();
        let mut text = format!(
            "/// {} distinct SPIR-V modules for {} stages, {bytes} bytes.\n",
            self.distinct.len(),
            self.of_job.len()
        );
        text.push_str(&format!("pub const SPIRV_BYTES: usize = {bytes};\n"));
        for i in 0..self.distinct.len() {
            writeln!(
                text,
                "static SPV_{i}: &[u8] = include_bytes!(concat!(env!(\"OUT_DIR\"), \"/spv/{i}.spv\"));"
            )
            .unwrap();
        }
        text
    }
}
