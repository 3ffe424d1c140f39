//! The built-in shapes as a scene names them: which shape, how finely, how often the texture repeats.
//! `geometry::shapes` builds their meshes.

/// Torus distance from the centre to the middle of the tube.
pub const TORUS_MAJOR_RADIUS: f32 = 0.75;
/// Torus tube radius.
pub const TORUS_MINOR_RADIUS: f32 = 0.25;
/// Upper bound on [`ShapeDesc::subdivisions`]: keeps vertex indices within `u32` and stops a typo
/// from allocating gigabytes.
pub const MAX_SUBDIVISIONS: u32 = 2048;

/// The plane's texture coordinates at `(x, z)` for tiling 1 (docs/scene-format.md, "Texture
/// coordinates"): u runs along +X and v along +Z, so from a camera on +Z looking toward -Z, the
/// default, the image's first row lies along the far edge and it reads the right way round.
/// Tangent space is then `T` = +X, `B` = `dP/dv` = +Z, `N` = +Y, handedness `w = -1`.
pub fn plane_uv(x: f64, z: f64) -> [f64; 2] {
    [(x + 1.0) / 2.0, (z + 1.0) / 2.0]
}

/// A world (object-space) vector of the plane in its tangent space `(T, B, N)` = (+X, +Z, +Y).
pub fn plane_tangent_space(world: [f64; 3]) -> [f64; 3] {
    [world[0], world[2], world[1]]
}

/// The built-in shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// 2 x 2 square in the XZ plane, normal +Y, 4 vertices: the reference surface.
    Plane,
    /// 2 x 2 x 2 cube centred at the origin; every face has UVs 0..k and its own flat frame.
    Cube,
    /// UV sphere of radius 1; u runs twice round the equator so texels are square there.
    Sphere,
    /// Regular icosahedron inscribed in the unit sphere, flat shaded; each face maps to the same
    /// equilateral triangle `(0,0) (1,0) (1/2, sqrt(3)/2)` in UV space.
    Icosahedron,
    /// Radius 1, height 2 (y in -1..1), with caps mapped like the disk; u runs three times round.
    Cylinder,
    /// Radius 1 in the XZ plane, normal +Y, UVs exactly as on the plane.
    Disk,
    /// Major radius [`TORUS_MAJOR_RADIUS`] (0.75), minor radius [`TORUS_MINOR_RADIUS`] (0.25), around
    /// the Y axis; u runs three times along the tube, v once round it.
    Torus,
    /// The plane subdivided into n x n quads, for techniques that displace vertices.
    Grid,
}

impl Shape {
    /// Every shape, in the order menus and test sweeps list them.
    pub const ALL: [Shape; 8] = [
        Shape::Plane,
        Shape::Cube,
        Shape::Sphere,
        Shape::Icosahedron,
        Shape::Cylinder,
        Shape::Disk,
        Shape::Torus,
        Shape::Grid,
    ];

    /// Lower-case name, as used in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Plane => "plane",
            Shape::Cube => "cube",
            Shape::Sphere => "sphere",
            Shape::Icosahedron => "icosahedron",
            Shape::Cylinder => "cylinder",
            Shape::Disk => "disk",
            Shape::Torus => "torus",
            Shape::Grid => "grid",
        }
    }

    /// The shape called `name` (exactly as [`Shape::name`] spells it).
    pub fn from_name(name: &str) -> Option<Shape> {
        Shape::ALL.into_iter().find(|shape| shape.name() == name)
    }

    /// What `subdivisions = 0` means: segments around the curved shapes, quads per side of the grid,
    /// quads (cube) or triangle splits (icosahedron) per edge of a flat face. The plane ignores it.
    pub fn default_subdivisions(self) -> u32 {
        match self {
            Shape::Plane | Shape::Cube | Shape::Icosahedron => 1,
            Shape::Sphere | Shape::Cylinder | Shape::Disk | Shape::Torus => 64,
            Shape::Grid => 128,
        }
    }
}

/// What to build: a shape, its UV tiling and its tessellation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeDesc {
    pub shape: Shape,
    /// UV tiling factor k: every texture coordinate is multiplied by it. Default 1.
    pub tiling: f32,
    /// Tessellation, see [`Shape::default_subdivisions`]. 0 picks the shape's default, larger values
    /// are clamped to [`MAX_SUBDIVISIONS`], and the curved shapes use at least 3 segments (torus 6).
    pub subdivisions: u32,
}

impl Default for ShapeDesc {
    fn default() -> Self {
        ShapeDesc {
            shape: Shape::Plane,
            tiling: 1.0,
            subdivisions: 0,
        }
    }
}
