//! Colour maps: piecewise-linear through published anchor colours (docs/reference.md,
//! "render"). Not the 256-entry tables of matplotlib, but their anchors at ninths (viridis,
//! magma) or quarters (coolwarm), so a picture's colours are matplotlib's within a few units.

/// A colour map from `[0, 1]` to RGB.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum Colormap {
    /// Perceptually uniform, dark blue to yellow (matplotlib's default).
    #[default]
    Viridis,
    /// Perceptually uniform, black to light yellow.
    Magma,
    /// Moreland's diverging blue-grey-red, for signed fields.
    Coolwarm,
    /// Black to white.
    Gray,
}

spdeshape_names::named!(Colormap, "colour map" {
    Colormap::Viridis => "viridis": "Perceptually uniform, dark blue to yellow",
    Colormap::Magma => "magma": "Perceptually uniform, black to light yellow",
    Colormap::Coolwarm => "coolwarm": "Diverging blue-grey-red, for signed fields",
    Colormap::Gray => "gray": "Black to white",
});

const VIRIDIS: [[u8; 3]; 9] = [
    [0x44, 0x01, 0x54],
    [0x47, 0x2c, 0x7a],
    [0x3b, 0x51, 0x8b],
    [0x2c, 0x71, 0x8e],
    [0x21, 0x90, 0x8d],
    [0x27, 0xad, 0x81],
    [0x5c, 0xc8, 0x63],
    [0xaa, 0xdc, 0x32],
    [0xfd, 0xe7, 0x25],
];
const MAGMA: [[u8; 3]; 9] = [
    [0x00, 0x00, 0x04],
    [0x1c, 0x10, 0x44],
    [0x4f, 0x12, 0x7b],
    [0x81, 0x25, 0x81],
    [0xb5, 0x36, 0x7a],
    [0xe5, 0x50, 0x64],
    [0xfb, 0x87, 0x61],
    [0xfe, 0xc2, 0x87],
    [0xfc, 0xfd, 0xbf],
];
const COOLWARM: [[u8; 3]; 5] = [
    [0x3b, 0x4c, 0xc0],
    [0x7b, 0x9f, 0xf9],
    [0xdd, 0xdd, 0xdd],
    [0xf4, 0x9a, 0x7b],
    [0xb4, 0x04, 0x26],
];
const GRAY: [[u8; 3]; 2] = [[0, 0, 0], [255, 255, 255]];

impl Colormap {
    /// The sRGB anchors (0..255) the map interpolates between, from `t = 0` to `t = 1`.
    pub fn anchors(self) -> &'static [[u8; 3]] {
        match self {
            Colormap::Viridis => &VIRIDIS,
            Colormap::Magma => &MAGMA,
            Colormap::Coolwarm => &COOLWARM,
            Colormap::Gray => &GRAY,
        }
    }

    /// The colour at `t`, clamped to `[0, 1]` (NaN gives the colour at 0).
    pub fn rgb(self, t: f64) -> [f32; 3] {
        let a = self.anchors();
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        let x = t * (a.len() - 1) as f64;
        let i = (x.floor() as usize).min(a.len() - 2);
        let f = (x - i as f64) as f32;
        let mut c = [0f32; 3];
        for k in 0..3 {
            c[k] = (a[i][k] as f32 * (1.0 - f) + a[i + 1][k] as f32 * f) / 255.0;
        }
        c
    }

    /// The colour at `t` as bytes.
    pub fn rgb8(self, t: f64) -> [u8; 3] {
        let c = self.rgb(t);
        [to8(c[0]), to8(c[1]), to8(c[2])]
    }
}

/// A `[0, 1]` channel as a byte (rounded).
pub fn to8(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0).round() as u8
}

#[cfg(test)]
mod tests {
    use super::*;
    use spdeshape_names::Named;

    #[test]
    fn ends_are_the_anchors_and_the_maps_are_continuous() {
        for &m in Colormap::ALL {
            let a = m.anchors();
            assert_eq!(m.rgb8(0.0), a[0]);
            assert_eq!(m.rgb8(1.0), a[a.len() - 1]);
            assert_eq!(m.rgb8(-3.0), a[0]);
            assert_eq!(m.rgb8(f64::NAN), a[0]);
            let mut prev = m.rgb(0.0);
            for i in 1..=1000 {
                let c = m.rgb(i as f64 / 1000.0);
                for k in 0..3 {
                    assert!((c[k] - prev[k]).abs() < 0.01, "{m:?} jumps at {i}");
                }
                prev = c;
            }
        }
    }
}
