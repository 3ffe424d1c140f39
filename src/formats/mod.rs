//! Everything that reads a file: scene XML with its fields and `--set` overrides, the built-in presets,
//! OBJ/MTL and glTF models, image decoding, texture sets, the tuning file and the texture-convention
//! check. Each reader turns text or bytes into the model (`crate::model`) and names the file, line or field of
//! whatever it refuses.

pub mod block;
pub mod check_textures;
pub mod convention;
pub mod embedded_images;
pub mod fields;
pub mod gltf;
pub mod image;
pub mod map_kind;
pub mod obj;
pub mod overrides;
pub mod presets;
pub mod scene_source;
pub mod shared_data;
pub mod texture_set;
pub mod tuning_file;
pub mod xml;
