//! Mesh writers for CAD (the paper's Fig. 21 was built "with a CAD software"): ASCII and
//! binary STL, Wavefront OBJ.

use super::mesh::{face_normal, Mesh};
use std::fmt::Write;

impl Mesh {
    /// ASCII STL: one facet per triangle with its unit normal (zero for a degenerate one).
    ///
    /// ```
    /// use vertebra::workspace::Mesh;
    /// let m = Mesh { positions: vec![0., 0., 0., 1., 0., 0., 0., 1., 0.], indices: vec![0, 1, 2] };
    /// let stl = m.to_stl("tri");
    /// assert!(stl.starts_with("solid tri\n") && stl.ends_with("endsolid tri\n"));
    /// assert!(stl.contains("facet normal 0 0 1"));
    /// ```
    pub fn to_stl(&self, name: &str) -> String {
        let mut s = String::with_capacity(260 * self.triangle_count() + 64);
        let _ = writeln!(s, "solid {name}");
        for [a, b, c] in self.triangles() {
            let n = unit(face_normal(self.vertex(a), self.vertex(b), self.vertex(c)));
            let _ = writeln!(s, "  facet normal {} {} {}", n[0], n[1], n[2]);
            s.push_str("    outer loop\n");
            for v in [a, b, c] {
                let p = self.vertex(v);
                let _ = writeln!(s, "      vertex {} {} {}", p[0], p[1], p[2]);
            }
            s.push_str("    endloop\n  endfacet\n");
        }
        let _ = writeln!(s, "endsolid {name}");
        s
    }

    /// Binary STL: an 80-byte header, the triangle count, then per triangle its normal and
    /// vertices as little-endian f32 and a zero attribute word.
    ///
    /// ```
    /// use vertebra::workspace::Mesh;
    /// let m = Mesh { positions: vec![0., 0., 0., 1., 0., 0., 0., 1., 0.], indices: vec![0, 1, 2] };
    /// assert_eq!(m.to_stl_binary().len(), 84 + 50);
    /// ```
    pub fn to_stl_binary(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(84 + 50 * self.triangle_count());
        let mut header = [0u8; 80];
        let title = b"vertebra mesh";
        header[..title.len()].copy_from_slice(title);
        out.extend_from_slice(&header);
        out.extend_from_slice(&(self.triangle_count() as u32).to_le_bytes());
        for [a, b, c] in self.triangles() {
            let n = unit(face_normal(self.vertex(a), self.vertex(b), self.vertex(c)));
            for x in n
                .into_iter()
                .chain([a, b, c].into_iter().flat_map(|v| self.vertex(v)))
            {
                out.extend_from_slice(&(x as f32).to_le_bytes());
            }
            out.extend_from_slice(&[0, 0]);
        }
        out
    }

    /// Wavefront OBJ: `v x y z` lines then `f a b c` (1-based) lines.
    ///
    /// ```
    /// use vertebra::workspace::Mesh;
    /// let m = Mesh { positions: vec![0., 0., 0., 1., 0., 0., 0., 1., 0.], indices: vec![0, 1, 2] };
    /// assert_eq!(m.to_obj(), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    /// ```
    pub fn to_obj(&self) -> String {
        let mut s = String::with_capacity(40 * (self.vertex_count() + self.triangle_count()));
        for i in 0..self.vertex_count() {
            let p = self.vertex(i);
            let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
        }
        for [a, b, c] in self.triangles() {
            let _ = writeln!(s, "f {} {} {}", a + 1, b + 1, c + 1);
        }
        s
    }
}

fn unit(n: [f64; 3]) -> [f64; 3] {
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 {
        n.map(|x| x / len)
    } else {
        [0.0; 3]
    }
}
