//! A triangulation under half-edge collapses: the faces, which of them are left, and the
//! faces around each vertex. Shared by the paired decimation and the local remeshing.

/// Faces (`#F by 3`), their `alive` flags and each vertex's faces (`vf`, `#V` lists).
pub(crate) struct Fans {
    /// The faces, collapsed ones included (see `alive`).
    pub faces: Vec<[u32; 3]>,
    /// Whether each face is still in the triangulation.
    pub alive: Vec<bool>,
    /// The live faces around each vertex.
    pub vf: Vec<Vec<u32>>,
}

impl Fans {
    /// The fans of `faces` on `n` vertices.
    pub fn new(n: usize, faces: &[[u32; 3]]) -> Self {
        let mut vf: Vec<Vec<u32>> = vec![Vec::new(); n];
        for (i, f) in faces.iter().enumerate() {
            for &v in f {
                vf[v as usize].push(i as u32);
            }
        }
        Fans {
            faces: faces.to_vec(),
            alive: vec![true; faces.len()],
            vf,
        }
    }

    /// The neighbours of `v`, sorted.
    pub fn neighbours(&self, v: usize) -> Vec<u32> {
        let mut nb = Vec::new();
        self.neighbours_into(v, &mut nb);
        nb
    }

    /// The neighbours of `v`, sorted, into `out` (its contents replaced).
    pub fn neighbours_into(&self, v: usize, out: &mut Vec<u32>) {
        out.clear();
        out.extend(
            self.vf[v]
                .iter()
                .flat_map(|&f| self.faces[f as usize])
                .filter(|&w| w as usize != v),
        );
        out.sort_unstable();
        out.dedup();
    }

    /// The link condition of the edge `u`-`v`, given both vertices' sorted neighbours:
    /// they share exactly the two vertices opposite the edge and two faces. Those faces
    /// (in `u`'s fan order) when it holds (a collapse then keeps a closed surface a
    /// manifold), `None` otherwise.
    pub fn link(&self, u: usize, v: usize, nu: &[u32], nv: &[u32]) -> Option<[u32; 2]> {
        let common = nu.iter().filter(|w| nv.binary_search(w).is_ok()).count();
        let mut shared = self.vf[u]
            .iter()
            .copied()
            .filter(|&f| self.faces[f as usize].contains(&(v as u32)));
        let pair = [shared.next()?, shared.next()?];
        (common == 2 && shared.next().is_none()).then_some(pair)
    }

    /// The half-edge collapse `u -> v`: the `shared` faces go, `u`'s other faces take `v`
    /// for `u`; `u` is left with no face.
    pub fn collapse(&mut self, u: usize, v: usize, shared: &[u32]) {
        for &f in shared {
            self.alive[f as usize] = false;
            for &w in &self.faces[f as usize] {
                self.vf[w as usize].retain(|&g| g != f);
            }
        }
        let moved = std::mem::take(&mut self.vf[u]);
        for &f in &moved {
            for w in self.faces[f as usize].iter_mut() {
                if *w as usize == u {
                    *w = v as u32;
                }
            }
        }
        self.vf[v].extend(moved);
    }

    /// The faces left, in their order.
    pub fn into_faces(self) -> Vec<[u32; 3]> {
        self.faces
            .into_iter()
            .zip(self.alive)
            .filter(|(_, a)| *a)
            .map(|(f, _)| f)
            .collect()
    }
}
