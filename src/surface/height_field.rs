//! The height field as the exact oracle and the precomputed surface data read it: a height map at
//! mip 0 in f64, sampled bilinearly as the GPU samples it (docs/architecture.md, section 5).

/// A `width` x `height` height map at mip 0, row-major, row 0 (v near 0) first, values in `[0, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    /// Number of columns (texels along u).
    pub width: usize,
    /// Number of rows (texels along v).
    pub height: usize,
    /// `width * height` heights, `data[j * width + i]` is column `i` of row `j`.
    pub data: Vec<f32>,
}

impl HeightField {
    /// Wraps `data` (row-major, row 0 first). Panics if the size is zero or `data` has the wrong
    /// length.
    pub fn new(width: usize, height: usize, data: Vec<f32>) -> Self {
        assert!(
            width > 0 && height > 0,
            "height field must not be empty ({width}x{height})"
        );
        assert_eq!(
            data.len(),
            width * height,
            "height field data length for {width}x{height}"
        );
        Self {
            width,
            height,
            data,
        }
    }

    /// Builds a field from `f(column, row)`.
    pub fn from_fn(width: usize, height: usize, f: impl Fn(usize, usize) -> f32) -> Self {
        let f = &f;
        let data = (0..height)
            .flat_map(|j| (0..width).map(move |i| f(i, j)))
            .collect();
        Self::new(width, height, data)
    }

    /// Texel `(i, j)` with repeat wrap: any integer indices are taken modulo the size.
    pub fn texel(&self, i: i64, j: i64) -> f64 {
        let i = i.rem_euclid(self.width as i64) as usize;
        let j = j.rem_euclid(self.height as i64) as usize;
        f64::from(self.data[j * self.width + i])
    }

    /// Bilinear sample at `(u, v)` with repeat wrap, as a GPU sampler reads mip 0 (exact weights).
    pub fn sample(&self, u: f64, v: f64) -> f64 {
        let x = u * self.width as f64 - 0.5;
        let y = v * self.height as f64 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        // Wrap before converting, so `i + 1` cannot overflow for huge coordinates (exact: x0, y0
        // are integers).
        let i = x0.rem_euclid(self.width as f64) as i64;
        let j = y0.rem_euclid(self.height as f64) as i64;
        let row0 = lerp(self.texel(i, j), self.texel(i + 1, j), fx);
        let row1 = lerp(self.texel(i, j + 1), self.texel(i + 1, j + 1), fx);
        lerp(row0, row1, fy)
    }
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}
