//! Height fields and everything precomputed from a height map: the generated sets, the height field
//! the exact oracle and the precomputations read, the averaged mips, the max-mip hierarchy and its
//! packed bounds, and the cone maps with their cache; the folders and files of the on-disk caches.

pub mod cone;
pub mod cone_cache;
pub mod disk_cache;
pub mod height_field;
pub mod height_mips;
pub mod maxmip;
pub mod packed_maxmip;
pub mod reduce;
pub mod texgen;
