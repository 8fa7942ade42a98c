//! Numbers in a C3D file: the three processor formats of the C3D standard (C3D.org, "The C3D
//! File Format User Guide", 2008, ch. 3): Intel (little-endian IEEE), DEC (little-endian words,
//! VAX F-float) and SGI/MIPS (big-endian IEEE).

/// The processor that wrote the file (parameter-section byte 4: 83 + this number).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Processor {
    Intel,
    Dec,
    Mips,
}

impl Processor {
    /// From the parameter section's fourth byte (84, 85 or 86).
    pub fn from_byte(b: u8) -> Option<Processor> {
        match b {
            84 => Some(Processor::Intel),
            85 => Some(Processor::Dec),
            86 => Some(Processor::Mips),
            _ => None,
        }
    }

    /// A 16-bit signed integer.
    pub fn i16(self, b: [u8; 2]) -> i16 {
        match self {
            Processor::Intel | Processor::Dec => i16::from_le_bytes(b),
            Processor::Mips => i16::from_be_bytes(b),
        }
    }

    /// A 16-bit unsigned integer.
    pub fn u16(self, b: [u8; 2]) -> u16 {
        self.i16(b) as u16
    }

    /// A 32-bit float. A VAX F-float has its 16-bit words swapped against IEEE and an exponent
    /// bias larger by 2, so the IEEE value of the swapped bytes is four times the number.
    pub fn f32(self, b: [u8; 4]) -> f32 {
        match self {
            Processor::Intel => f32::from_le_bytes(b),
            Processor::Mips => f32::from_be_bytes(b),
            Processor::Dec => {
                if b[1] == 0 && b[0] == 0 {
                    // A zero exponent is zero (or a reserved operand) in F-float.
                    return 0.0;
                }
                f32::from_le_bytes([b[2], b[3], b[0], b[1]]) / 4.0
            }
        }
    }
}

/// Bounds-checked reads from the bytes of one file.
pub struct Bytes<'a> {
    pub data: &'a [u8],
    pub proc: Processor,
}

impl Bytes<'_> {
    pub fn get<const N: usize>(&self, at: usize) -> Option<[u8; N]> {
        self.data.get(at..at + N).map(|s| s.try_into().expect("slice of length N"))
    }
    pub fn i16(&self, at: usize) -> Option<i16> {
        self.get::<2>(at).map(|b| self.proc.i16(b))
    }
    pub fn u16(&self, at: usize) -> Option<u16> {
        self.get::<2>(at).map(|b| self.proc.u16(b))
    }
    pub fn f32(&self, at: usize) -> Option<f32> {
        self.get::<4>(at).map(|b| self.proc.f32(b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dec_float_one_and_intel_and_mips_agree() {
        // 1.0 as a VAX F-float: sign 0, exponent 129, fraction 0 -> words 0x4080, 0x0000.
        assert_eq!(Processor::Dec.f32([0x80, 0x40, 0x00, 0x00]), 1.0);
        assert_eq!(Processor::Dec.f32([0x80, 0xc0, 0x00, 0x00]), -1.0);
        let x = -0.01_f32;
        assert_eq!(Processor::Intel.f32(x.to_le_bytes()), x);
        assert_eq!(Processor::Mips.f32(x.to_be_bytes()), x);
        assert_eq!(Processor::Mips.i16((-7_i16).to_be_bytes()), -7);
    }
}
