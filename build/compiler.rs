//! The GLSL compiler build.rs runs: `glslc` (shaderc's command-line compiler), found through `GLSLC`,
//! `VULKAN_SDK/bin`, then `PATH`, one process per module with as many at once as there are cores;
//! or, with the `shaderc-from-source` feature, the shaderc crate built from source.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// A shader stage, as `glslc -fshader-stage` names it.
#[derive(Clone, Copy)]
pub enum Stage {
    Vertex,
    TessControl,
    TessEvaluation,
    Fragment,
}

impl Stage {
    #[cfg_attr(feature = "shaderc-from-source", allow(dead_code))]
    fn glslc_name(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::TessControl => "tesc",
            Stage::TessEvaluation => "tese",
            Stage::Fragment => "frag",
        }
    }
}

/// One module to compile: a file of `glsl/` with `#define`s (each defined as 1).
pub struct Job {
    pub file: &'static str,
    pub stage: Stage,
    pub defines: Vec<&'static str>,
}

impl Job {
    pub fn new(file: &'static str, stage: Stage, defines: Vec<&'static str>) -> Job {
        Job {
            file,
            stage,
            defines,
        }
    }

    /// The file and the defines, as the build's messages name a module.
    pub fn name(&self) -> String {
        format!("{} [{}]", self.tag(), self.defines.join(" "))
    }

    /// The file as messages name it, relative to the crate: `glsl/surface.frag`.
    fn tag(&self) -> String {
        format!("glsl/{}", self.file)
    }

    fn error(&self, message: &str) -> String {
        format!(
            "GLSL compile error in {} with defines [{}]:\n{}",
            self.tag(),
            self.defines.join(" "),
            message.trim_end()
        )
    }
}

/// A compiled module and the compiler's warnings, each naming the file and the defines.
pub struct Module {
    pub spirv: Vec<u8>,
    pub warnings: Vec<String>,
}

pub enum Compiler {
    #[cfg_attr(feature = "shaderc-from-source", allow(dead_code))]
    Glslc(PathBuf),
    #[cfg(feature = "shaderc-from-source")]
    Shaderc,
}

const MISSING: &str = "tmtechs needs a GLSL compiler to build its shaders, and found none:\n\
    install `glslc` (Debian/Ubuntu: `apt install glslc`; it is also in every Vulkan SDK, found \
    through VULKAN_SDK), or name it with GLSLC=/path/to/glslc, or build the shaderc crate from \
    source with `cargo build --features shaderc-from-source` (needs cmake, ninja, python3 and a \
    C++ compiler).";

impl Compiler {
    /// The shaderc crate when the feature asks for it; otherwise `glslc` from `GLSLC`,
    /// `VULKAN_SDK/bin` or `PATH`, or the message that says what to install.
    pub fn find() -> Result<Compiler, String> {
        #[cfg(feature = "shaderc-from-source")]
        return Ok(Compiler::Shaderc);
        #[allow(unreachable_code)]
        find_glslc()
            .map(Compiler::Glslc)
            .ok_or_else(|| MISSING.to_string())
    }

    /// Compiles every job, in parallel, and returns the modules in the jobs' order; the first
    /// failure's message otherwise.
    pub fn compile_all(
        &self,
        root: &Path,
        generated: &Path,
        jobs: &[Job],
    ) -> Result<Vec<Module>, String> {
        let next = AtomicUsize::new(0);
        let results: Mutex<Vec<Option<Result<Module, String>>>> =
            Mutex::new((0..jobs.len()).map(|_| None).collect());
        let workers = std::thread::available_parallelism().map_or(1, |n| n.get());
        std::thread::scope(|scope| {
            for _ in 0..workers.min(jobs.len()) {
                scope.spawn(|| loop {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    let Some(job) = jobs.get(index) else { break };
                    let result = self.compile(root, generated, job);
                    results.lock().unwrap()[index] = Some(result);
                });
            }
        });
        results
            .into_inner()
            .unwrap()
            .into_iter()
            .map(|r| r.expect("every job ran"))
            .collect()
    }

    fn compile(&self, root: &Path, generated: &Path, job: &Job) -> Result<Module, String> {
        match self {
            Compiler::Glslc(glslc) => glslc_compile(glslc, root, generated, job),
            #[cfg(feature = "shaderc-from-source")]
            Compiler::Shaderc => shaderc_compile(root, generated, job),
        }
    }
}

fn find_glslc() -> Option<PathBuf> {
    if let Some(path) = std::env::var_os("GLSLC") {
        return Some(PathBuf::from(path));
    }
    let sdk = std::env::var_os("VULKAN_SDK").map(|sdk| PathBuf::from(sdk).join("bin"));
    let path = std::env::var_os("PATH");
    let dirs = sdk
        .into_iter()
        .chain(path.iter().flat_map(std::env::split_paths));
    dirs.map(|dir| dir.join(if cfg!(windows) { "glslc.exe" } else { "glslc" }))
        .find(|candidate| candidate.is_file())
}

/// One `glslc` run from the crate's folder, so that its messages read `glsl/surface.frag:12: error`.
fn glslc_compile(glslc: &Path, root: &Path, generated: &Path, job: &Job) -> Result<Module, String> {
    let mut command = std::process::Command::new(glslc);
    command
        .current_dir(root)
        .arg("--target-env=vulkan1.3")
        .arg(format!("-fshader-stage={}", job.stage.glslc_name()))
        .arg("-Iglsl/include")
        .arg(format!("-I{}", generated.display()))
        .args(job.defines.iter().map(|d| format!("-D{d}=1")))
        .arg(job.tag())
        .args(["-o", "-"]);
    let output = command
        .output()
        .map_err(|e| format!("cannot run {}: {e}\n{MISSING}", glslc.display()))?;
    let stderr = String::from_utf8_lossy(&output.stderr);
    if !output.status.success() {
        return Err(job.error(&stderr));
    }
    let warnings = stderr
        .lines()
        .filter(|line| !line.trim().is_empty())
        .map(|line| format!("{}: {line}", job.name()))
        .collect();
    Ok(Module {
        spirv: output.stdout,
        warnings,
    })
}

#[cfg(feature = "shaderc-from-source")]
fn shaderc_compile(root: &Path, generated: &Path, job: &Job) -> Result<Module, String> {
    use shaderc::{CompileOptions, Compiler, EnvVersion, IncludeType, ShaderKind, TargetEnv};
    let tag = job.tag();
    let path = root.join(&tag);
    let source = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut options = CompileOptions::new().map_err(|e| format!("shaderc options: {e}"))?;
    options.set_target_env(TargetEnv::Vulkan, EnvVersion::Vulkan1_3 as u32);
    for define in &job.defines {
        options.add_macro_definition(define, Some("1"));
    }
    let include_dirs = [root.join("glsl/include"), generated.to_path_buf()];
    options.set_include_callback(move |name, _kind: IncludeType, _from, _depth| {
        let path = include_dirs
            .iter()
            .map(|dir| dir.join(name))
            .find(|path| path.is_file())
            .unwrap_or_else(|| include_dirs[0].join(name));
        std::fs::read_to_string(&path)
            .map(|content| shaderc::ResolvedInclude {
                resolved_name: path.display().to_string(),
                content,
            })
            .map_err(|e| format!("cannot include {}: {e}", path.display()))
    });
    let kind = match job.stage {
        Stage::Vertex => ShaderKind::Vertex,
        Stage::TessControl => ShaderKind::TessControl,
        Stage::TessEvaluation => ShaderKind::TessEvaluation,
        Stage::Fragment => ShaderKind::Fragment,
    };
    let compiler = Compiler::new().map_err(|e| format!("shaderc failed to initialise: {e}"))?;
    let artifact = compiler
        .compile_into_spirv(&source, kind, &tag, "main", Some(&options))
        .map_err(|e| job.error(&e.to_string()))?;
    let warnings = if artifact.get_num_warnings() > 0 {
        let text = artifact.get_warning_messages().replace('\n', " | ");
        vec![format!("{}: {text}", job.name())]
    } else {
        Vec::new()
    };
    Ok(Module {
        spirv: artifact.as_binary_u8().to_vec(),
        warnings,
    })
}
