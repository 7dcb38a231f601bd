//! The closed gray-matter boundary: the pial and white surfaces cut at the medial wall and
//! stitched along their cut loops by a band of triangles.

use crate::pair::{Side, SurfacePair};
use crate::MeshgenError;
use spdeshape_mesh::Point;
use std::collections::HashMap;

/// Face label of the medial band that stitches the pial cut to the white cut.
pub const BAND: u8 = 3;

/// A closed, consistently outward-oriented triangle surface bounding the gray matter.
///
/// Shell vertex `i` is vertex `source[i].1` of surface `source[i].0`. The pial part keeps
/// its orientation, the white part is reversed (its outside is the gray matter), and each
/// border edge `a -> b` of the cut pial part gets the band triangles
/// `(b_p, a_p, a_w)` and `(b_p, a_w, b_w)`.
#[derive(Clone, Debug)]
pub struct Shell {
    /// Which surface vertex each shell vertex is.
    pub source: Vec<(Side, u32)>,
    /// Triangles on shell vertices.
    pub faces: Vec<[u32; 3]>,
    /// Per face: 1 pial, 2 white, [`BAND`].
    pub labels: Vec<u8>,
    /// Number of band loops (closed cut curves).
    pub loops: usize,
    /// Surface vertices marked cortex that are left out (and counted): those no kept
    /// triangle uses, and those of small cortex islands (pieces with under a tenth of the
    /// largest piece's triangles).
    pub dropped_cortex: Vec<u32>,
}

impl Shell {
    /// Cuts away every triangle with a vertex outside `cortex` and stitches the borders.
    /// Border vertices where the kept region pinches (two border loops through one vertex)
    /// are moved out of the cortex until every loop is simple, so the band is a manifold.
    ///
    /// # Errors
    /// [`MeshgenError::Mask`] when the mask keeps no triangle or has the wrong length.
    pub fn build(pair: &SurfacePair, cortex: &[bool]) -> Result<Self, MeshgenError> {
        let n = pair.n_vertices();
        if cortex.len() != n {
            return Err(MeshgenError::Mask(format!(
                "it has {} entries but the surfaces have {n} vertices",
                cortex.len()
            )));
        }
        let mut cortex = cortex.to_vec();
        let mut islanded = Vec::new();
        let (kept, border) = loop {
            let kept: Vec<usize> = (0..pair.faces.len())
                .filter(|&f| pair.faces[f].iter().all(|&v| cortex[v as usize]))
                .collect();
            // Small islands of cortex (inside the medial wall, say) would become tiny
            // closed pieces of their own, often inside out: drop pieces with less than a
            // tenth of the largest piece's triangles (their vertices are reported).
            let islands = small_pieces(n, &pair.faces, &kept);
            if !islands.is_empty() {
                for v in islands {
                    if cortex[v as usize] {
                        cortex[v as usize] = false;
                        islanded.push(v);
                    }
                }
                continue;
            }
            if kept.is_empty() {
                return Err(MeshgenError::Mask(
                    "it removes every triangle (no triangle has all three vertices in the cortex); check the mask, or the --wall-tol of the automatic one"
                        .into(),
                ));
            }
            let mut dir: HashMap<(u32, u32), u32> = HashMap::new();
            for &f in &kept {
                let t = pair.faces[f];
                for k in 0..3 {
                    *dir.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
                }
            }
            let border: Vec<(u32, u32)> = {
                let mut b: Vec<(u32, u32)> = dir
                    .keys()
                    .filter(|&&(a, b)| !dir.contains_key(&(b, a)))
                    .copied()
                    .collect();
                b.sort_unstable();
                b
            };
            let mut out_deg = vec![0u8; n];
            for &(a, _) in &border {
                out_deg[a as usize] = out_deg[a as usize].saturating_add(1);
            }
            let pinched: Vec<usize> = (0..n).filter(|&v| out_deg[v] > 1).collect();
            if pinched.is_empty() {
                break (kept, border);
            }
            for v in pinched {
                cortex[v] = false;
            }
        };
        // Shell vertices: the kept pial vertices, then the same on the white side.
        let mut used = vec![false; n];
        for &f in &kept {
            for &v in &pair.faces[f] {
                used[v as usize] = true;
            }
        }
        let mut dropped_cortex: Vec<u32> = (0..n)
            .filter(|&v| cortex[v] && !used[v])
            .map(|v| v as u32)
            .collect();
        dropped_cortex.extend(islanded);
        dropped_cortex.sort_unstable();
        let mut index = vec![u32::MAX; n];
        let mut source = Vec::new();
        for v in 0..n {
            if used[v] {
                index[v] = source.len() as u32;
                source.push((Side::Pial, v as u32));
            }
        }
        let nk = source.len() as u32;
        for v in 0..n {
            if used[v] {
                source.push((Side::White, v as u32));
            }
        }
        let p = |v: u32| index[v as usize];
        let w = |v: u32| index[v as usize] + nk;
        let mut faces = Vec::with_capacity(2 * kept.len() + 2 * border.len());
        let mut labels = Vec::with_capacity(faces.capacity());
        for &f in &kept {
            let t = pair.faces[f];
            faces.push([p(t[0]), p(t[1]), p(t[2])]);
            labels.push(Side::Pial as u8);
        }
        for &f in &kept {
            let t = pair.faces[f];
            faces.push([w(t[0]), w(t[2]), w(t[1])]);
            labels.push(Side::White as u8);
        }
        for &(a, b) in &border {
            faces.push([p(b), p(a), w(a)]);
            faces.push([p(b), w(a), w(b)]);
            labels.push(BAND);
            labels.push(BAND);
        }
        // Each vertex has one outgoing border edge, so the border is a set of simple loops.
        let loops = {
            let next: HashMap<u32, u32> = border.iter().copied().collect();
            let mut seen = std::collections::HashSet::new();
            let mut count = 0;
            for &(a, _) in &border {
                if seen.insert(a) {
                    count += 1;
                    let mut c = next[&a];
                    while seen.insert(c) {
                        c = next[&c];
                    }
                }
            }
            count
        };
        Ok(Shell {
            source,
            faces,
            labels,
            loops,
            dropped_cortex,
        })
    }

    /// The shell's coordinates for the pair's current positions.
    pub fn positions(&self, pair: &SurfacePair) -> Vec<Point> {
        self.source
            .iter()
            .map(|&(s, v)| pair.side(s)[v as usize])
            .collect()
    }

    /// Number of shell vertices.
    pub fn n_vertices(&self) -> usize {
        self.source.len()
    }
}

/// Vertices of the vertex-connected pieces of `kept` faces with fewer than a tenth of the
/// largest piece's faces.
fn small_pieces(n: usize, faces: &[[u32; 3]], kept: &[usize]) -> Vec<u32> {
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for &f in kept {
        let t = faces[f];
        for k in 1..3 {
            let (a, b) = (find(&mut parent, t[0]), find(&mut parent, t[k]));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
            }
        }
    }
    let mut count: HashMap<u32, usize> = HashMap::new();
    for &f in kept {
        *count.entry(find(&mut parent, faces[f][0])).or_default() += 1;
    }
    let largest = count.values().copied().max().unwrap_or(0);
    let mut out = Vec::new();
    for &f in kept {
        let r = find(&mut parent, faces[f][0]);
        if 10 * count[&r] < largest {
            out.extend_from_slice(&faces[f]);
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}
