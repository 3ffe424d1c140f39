//! The flipbook of a technique along a camera path: an animated PNG whose every frame shows the
//! technique's picture, the supersampled reference's and the temporal residual |D_t| as a heat
//! map side by side (black at 0, red, yellow, white at `HEAT_FULL` and over).

use std::io::BufWriter;
use std::path::Path;

/// The residual (display luma) drawn white.
pub const HEAT_FULL: f32 = 0.1;

/// Frames per second the flipbook plays at.
pub const FPS: u16 = 15;

/// A flipbook shows at most this many frames, the path's first (16 s at `FPS`): a longer path is
/// measured whole, its flipbook stays small enough to open.
pub const MAX_FRAMES: usize = 240;

/// Collects a path's frames, each three panels wide.
pub struct Flipbook {
    width: u32,
    height: u32,
    frames: Vec<Vec<u8>>,
}

impl Flipbook {
    pub fn new(width: u32, height: u32) -> Flipbook {
        Flipbook {
            width,
            height,
            frames: Vec::new(),
        }
    }

    /// Adds a frame: the technique's and the reference's pictures (RGBA8) and |D_t| per pixel;
    /// past `MAX_FRAMES`, nothing.
    pub fn add(&mut self, picture: &[u8], reference: &[u8], residual: &[f32]) {
        if self.frames.len() >= MAX_FRAMES {
            return;
        }
        let w = self.width as usize;
        let mut frame = Vec::with_capacity(3 * picture.len());
        for y in 0..self.height as usize {
            let row = y * w * 4..(y + 1) * w * 4;
            frame.extend_from_slice(&picture[row.clone()]);
            frame.extend_from_slice(&reference[row]);
            for d in &residual[y * w..(y + 1) * w] {
                frame.extend(heat(*d));
            }
        }
        self.frames.push(frame);
    }

    /// Writes the animated PNG (looping).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        let fail = |e: &dyn std::fmt::Display| format!("cannot write {}: {e}", path.display());
        let file = std::fs::File::create(path).map_err(|e| fail(&e))?;
        let mut encoder = png::Encoder::new(BufWriter::new(file), 3 * self.width, self.height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder
            .set_animated(self.frames.len() as u32, 0)
            .map_err(|e| fail(&e))?;
        encoder.set_frame_delay(1, FPS).map_err(|e| fail(&e))?;
        let mut writer = encoder.write_header().map_err(|e| fail(&e))?;
        for frame in &self.frames {
            writer.write_image_data(frame).map_err(|e| fail(&e))?;
        }
        writer.finish().map_err(|e| fail(&e))
    }
}

/// The heat map's colour of a residual: black, red, yellow, white.
fn heat(d: f32) -> [u8; 4] {
    let t = (d / HEAT_FULL).clamp(0.0, 1.0) * 3.0;
    let channel = |start: f32| ((t - start).clamp(0.0, 1.0) * 255.0).round() as u8;
    [channel(0.0), channel(1.0), channel(2.0), 255]
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::AnimationDecoder;

    #[test]
    fn the_flipbook_decodes_with_its_frames_and_panels() {
        let dir = crate::test_dir::TempDir::new("flipbook", "decodes");
        let mut book = Flipbook::new(3, 2);
        for t in 0..4u8 {
            let picture = vec![t * 10; 3 * 2 * 4];
            let reference = vec![100; 3 * 2 * 4];
            book.add(&picture, &reference, &[0.0, 0.05, 1.0, 0.0, 0.0, 0.0]);
        }
        let path = dir.0.join("book.png");
        book.write(&path).unwrap();
        let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
        let decoder = image::codecs::png::PngDecoder::new(file).unwrap();
        let frames = decoder
            .apng()
            .unwrap()
            .into_frames()
            .collect_frames()
            .unwrap();
        assert_eq!(frames.len(), 4);
        let last = frames[3].buffer();
        assert_eq!(last.dimensions(), (9, 2));
        assert_eq!(last.get_pixel(0, 0).0, [30, 30, 30, 30]);
        assert_eq!(last.get_pixel(3, 0).0, [100, 100, 100, 100]);
        // The heat map: 0 black, 0.05 (half of full) between red and yellow, 1 white.
        assert_eq!(last.get_pixel(6, 0).0, [0, 0, 0, 255]);
        assert_eq!(last.get_pixel(7, 0).0, [255, 128, 0, 255]);
        assert_eq!(last.get_pixel(8, 0).0, [255, 255, 255, 255]);
    }
}
