//! The state vector's layout (docs/model.md, "Kinematics"; report §2.1):
//! `q = (x_G, z_G, θ, line 1: x1, z1, …, xn, zn, line 2: …)`, the lumped
//! masses of each line in order from the buoy, and `x = [q, u]` with
//! `u = q̇`. Every index into q is made here.

use std::fmt;
use std::ops::Range;

use nalgebra::Vector2;

/// The body's coordinates at the head of q: x_G, z_G and the roll θ.
pub const BODY: usize = 3;

/// Where each line's lumped masses sit in q.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Layout {
    /// Index in q of each line's first lumped mass.
    offsets: Vec<usize>,
    /// Each line's number of lumped masses.
    masses: Vec<usize>,
    dof: usize,
}

/// What a coordinate of q belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coordinate {
    /// One of the body's three: 0 x_G, 1 z_G, 2 θ.
    Body(usize),
    /// Lumped mass `mass` (0-based, from the buoy) of line `line` (0-based),
    /// its `axis` (0 x, 1 z).
    Mass {
        line: usize,
        mass: usize,
        axis: usize,
    },
}

impl fmt::Display for Coordinate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Coordinate::Body(r) => write!(f, "the buoy ({})", ["x", "z", "roll"][r]),
            Coordinate::Mass { line, mass, .. } => {
                write!(f, "mass {} of line {}", mass + 1, line + 1)
            }
        }
    }
}

impl Layout {
    /// The layout of lines with these numbers of lumped masses.
    pub fn new(masses: impl IntoIterator<Item = usize>) -> Self {
        let masses: Vec<usize> = masses.into_iter().collect();
        let mut offsets = Vec::with_capacity(masses.len());
        let mut dof = BODY;
        for &n in &masses {
            offsets.push(dof);
            dof += 2 * n;
        }
        Layout {
            offsets,
            masses,
            dof,
        }
    }

    /// Number of degrees of freedom m = 3 + 2 Σ n: the length of q.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Number of lines.
    pub fn lines(&self) -> usize {
        self.masses.len()
    }

    /// Number of lumped masses of line `line`.
    pub fn masses(&self, line: usize) -> usize {
        self.masses[line]
    }

    /// Index in q of the x coordinate of mass `k` (0-based) of line `line`;
    /// its z follows.
    pub fn index(&self, line: usize, k: usize) -> usize {
        self.offsets[line] + 2 * k
    }

    /// The indices in q of line `line`'s masses.
    pub fn range(&self, line: usize) -> Range<usize> {
        let start = self.offsets[line];
        start..start + 2 * self.masses[line]
    }

    /// Position (or velocity, or force) of mass `k` of line `line` in `q`.
    pub fn node(&self, q: &[f64], line: usize, k: usize) -> Vector2<f64> {
        let i = self.index(line, k);
        Vector2::new(q[i], q[i + 1])
    }

    /// Sets mass `k` of line `line` in `q` to `p`.
    pub fn set_node(&self, q: &mut [f64], line: usize, k: usize, p: Vector2<f64>) {
        let i = self.index(line, k);
        q[i] = p.x;
        q[i + 1] = p.y;
    }

    /// What coordinate `i` of q (or of u: `i` modulo m) belongs to.
    pub fn coordinate(&self, i: usize) -> Coordinate {
        let i = i % self.dof;
        if i < BODY {
            return Coordinate::Body(i);
        }
        let line = self.offsets.partition_point(|&o| o <= i) - 1;
        let rel = i - self.offsets[line];
        Coordinate::Mass {
            line,
            mass: rel / 2,
            axis: rel % 2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_coordinate_is_found_where_it_is_put() {
        let layout = Layout::new([2, 0, 3]);
        assert_eq!(layout.dof(), 3 + 2 * 5);
        assert_eq!(layout.range(1), 7..7);
        let mut seen = Vec::new();
        for line in 0..layout.lines() {
            for k in 0..layout.masses(line) {
                for axis in 0..2 {
                    let i = layout.index(line, k) + axis;
                    assert_eq!(
                        layout.coordinate(i),
                        Coordinate::Mass {
                            line,
                            mass: k,
                            axis
                        }
                    );
                    assert_eq!(layout.coordinate(i + layout.dof()), layout.coordinate(i));
                    seen.push(i);
                }
            }
        }
        assert_eq!(seen, (3..13).collect::<Vec<_>>());
        assert_eq!(layout.coordinate(2), Coordinate::Body(2));
        assert_eq!(layout.coordinate(9).to_string(), "mass 2 of line 3");
        let mut q = vec![0.0; layout.dof()];
        layout.set_node(&mut q, 2, 1, Vector2::new(4.0, 5.0));
        assert_eq!((q[9], q[10]), (4.0, 5.0));
        assert_eq!(layout.node(&q, 2, 1), Vector2::new(4.0, 5.0));
    }
}
