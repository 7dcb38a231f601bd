//! The surface as a graph for clusters: vertex adjacency along triangle edges between the
//! vertices kept (the cortex), and vertex areas (a third of each incident triangle's area,
//! the barycentric dual area, as FreeSurfer's `?h.area` and BrainStat use).
use crate::StatsError;

/// Vertex adjacency (CSR) and vertex areas of a triangle surface restricted to `live`
/// vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct Graph {
    /// `offsets[v]..offsets[v + 1]` index `neighbours` for vertex `v`.
    pub offsets: Vec<usize>,
    /// Neighbour lists, ascending, each edge in both directions.
    pub neighbours: Vec<u32>,
    /// Per vertex, its dual area (mm² for a surface in mm).
    pub area: Vec<f64>,
    /// Whether the vertex takes part (others have no neighbours).
    pub live: Vec<bool>,
}

impl Graph {
    /// The graph of the triangles `faces` on `points`, edges only between `live` vertices.
    ///
    /// # Errors
    /// A face index beyond the points, or `live` of another length.
    pub fn new(
        points: &[[f64; 3]],
        faces: &[[u32; 3]],
        live: &[bool],
    ) -> Result<Graph, StatsError> {
        let n = points.len();
        if live.len() != n {
            return Err(StatsError::Design(format!(
                "{} live flags for {n} vertices",
                live.len()
            )));
        }
        let mut area = vec![0.0; n];
        let mut edges: Vec<(u32, u32)> = Vec::with_capacity(6 * faces.len());
        for (fi, f) in faces.iter().enumerate() {
            if f.iter().any(|&v| v as usize >= n) {
                return Err(StatsError::Design(format!(
                    "triangle {fi} names a vertex beyond the {n} points"
                )));
            }
            let [a, b, c] = f.map(|v| points[v as usize]);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let x = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            let third = 0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt() / 3.0;
            for k in 0..3 {
                area[f[k] as usize] += third;
                let (p, q) = (f[k], f[(k + 1) % 3]);
                if live[p as usize] && live[q as usize] {
                    edges.push((p, q));
                    edges.push((q, p));
                }
            }
        }
        edges.sort_unstable();
        edges.dedup();
        let mut offsets = vec![0usize; n + 1];
        for &(p, _) in &edges {
            offsets[p as usize + 1] += 1;
        }
        for v in 0..n {
            offsets[v + 1] += offsets[v];
        }
        Ok(Graph {
            offsets,
            neighbours: edges.into_iter().map(|e| e.1).collect(),
            area,
            live: live.to_vec(),
        })
    }

    /// Vertices.
    pub fn n(&self) -> usize {
        self.area.len()
    }

    /// The neighbours of `v`.
    pub fn of(&self, v: usize) -> &[u32] {
        &self.neighbours[self.offsets[v]..self.offsets[v + 1]]
    }
}
