//! An 8-bit RGB picture, row by row from the top-left pixel (x right, y down).

/// A frame: `width * height` pixels of `[r, g, b]`, rows from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct RgbImage {
    pub width: u32,
    pub height: u32,
    /// `3 * width * height` bytes.
    pub data: Vec<u8>,
}

impl RgbImage {
    /// A picture filled with one colour.
    pub fn filled(width: u32, height: u32, rgb: [u8; 3]) -> Self {
        let n = width as usize * height as usize;
        let mut data = Vec::with_capacity(3 * n);
        for _ in 0..n {
            data.extend_from_slice(&rgb);
        }
        RgbImage { width, height, data }
    }

    /// The pixel at `(x, y)`.
    #[inline]
    pub fn get(&self, x: u32, y: u32) -> [u8; 3] {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    /// One row of `3 * width` bytes.
    #[inline]
    pub fn row(&self, y: u32) -> &[u8] {
        let w = 3 * self.width as usize;
        &self.data[y as usize * w..(y as usize + 1) * w]
    }

    /// Drop the alpha channel of RGBA bytes (the frames of a GIF, a PNG with alpha).
    pub fn from_rgba(width: u32, height: u32, rgba: &[u8]) -> Self {
        let data = rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
        RgbImage { width, height, data }
    }

    /// Grey to RGB.
    pub fn from_grey(width: u32, height: u32, grey: &[u8]) -> Self {
        let data = grey.iter().flat_map(|&v| [v, v, v]).collect();
        RgbImage { width, height, data }
    }
}
