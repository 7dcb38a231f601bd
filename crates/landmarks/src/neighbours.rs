//! Neighbourhoods of the kernels: Euclidean k-nearest neighbours (the project's one k-NN,
//! `spdeshape_descriptors::knn_graph`, ties by lowest index) or geodesic balls by a local
//! heat method, each with its union graph (docs/math.md §0, §7, §10).
use crate::LandmarkError;
use rayon::prelude::*;
use spdeshape_mesh::Point;

/// Directed and union k-nearest-neighbour lists with distances.
#[derive(Clone, Debug)]
pub struct Neighbours {
    /// Per point, its `k` nearest other points `(index, distance)`, nearest first (ties by
    /// index).
    pub directed: Vec<Vec<(u32, f64)>>,
    /// The union graph (`j ∈ N(i)` iff `i` is among `j`'s or `j` among `i`'s nearest),
    /// rows sorted by index.
    pub union: Vec<Vec<(u32, f64)>>,
}

impl Neighbours {
    /// The `k` nearest neighbours of every point.
    ///
    /// # Errors
    /// [`LandmarkError::Parameter`] unless `1 <= k < #points`.
    pub fn knn(points: &[Point], k: usize) -> Result<Self, LandmarkError> {
        let g = spdeshape_descriptors::knn_graph(points, k).map_err(|e| match e {
            spdeshape_descriptors::DescriptorError::Parameter(m) => LandmarkError::Parameter(m),
            other => LandmarkError::Descriptor(other),
        })?;
        Ok(Neighbours {
            directed: g.directed,
            union: g.union,
        })
    }

    /// Mean distance over the directed lists (the length scale of the baselines).
    pub fn mean_distance(&self) -> f64 {
        let (s, c) = self
            .directed
            .iter()
            .flatten()
            .fold((0.0, 0usize), |(s, c), e| (s + e.1, c + 1));
        s / c.max(1) as f64
    }
}

pub use spdeshape_mesh::MeshRef;

impl Neighbours {
    /// Geodesic balls by the heat method (docs/math.md §10 `neighbors = geodesic_ball`): for
    /// each vertex `v`, the radius `R_v` of its `k`-th Euclidean neighbour, and the vertices
    /// within geodesic distance `R_v`. The heat method runs locally (docs/math.md §10): on the
    /// elements of the Euclidean ball of radius `R_v` grown by 3 rings (a geodesic ball lies
    /// inside the Euclidean one), so each vertex costs a small factorization. Distances are the heat-method ones; the union graph
    /// symmetrizes as for [`Neighbours::knn`].
    ///
    /// # Errors
    /// [`LandmarkError::Parameter`] for a bad `k`; a failed local heat method.
    pub fn geodesic(mesh: MeshRef<'_>, k: usize) -> Result<Self, LandmarkError> {
        let (points, elems): (&[Point], Vec<Vec<u32>>) = match mesh {
            MeshRef::Tri(m) => (m.vertices(), m.faces().iter().map(|f| f.to_vec()).collect()),
            MeshRef::Tet(m) => (m.vertices(), m.tets().iter().map(|t| t.to_vec()).collect()),
        };
        let n = points.len();
        let euclid = Neighbours::knn(points, k)?;
        let mut vert_elems: Vec<Vec<u32>> = vec![Vec::new(); n];
        for (e, el) in elems.iter().enumerate() {
            for &v in el {
                vert_elems[v as usize].push(e as u32);
            }
        }
        let directed: Result<Vec<Vec<(u32, f64)>>, LandmarkError> = (0..n)
            .into_par_iter()
            .map(|v| {
                let r = euclid.directed[v].last().map_or(0.0, |e| e.1);
                // Patch: the Euclidean ball (the k nearest), grown by 3 rings.
                let mut inside: std::collections::BTreeSet<u32> =
                    euclid.directed[v].iter().map(|e| e.0).collect();
                inside.insert(v as u32);
                for _ in 0..3 {
                    let grow: Vec<u32> = inside
                        .iter()
                        .flat_map(|&u| vert_elems[u as usize].iter())
                        .flat_map(|&e| elems[e as usize].iter().copied())
                        .collect();
                    inside.extend(grow);
                }
                let ids: Vec<u32> = inside.into_iter().collect();
                let local = |g: u32| ids.binary_search(&g).ok();
                let mut sub_elems: Vec<Vec<u32>> = Vec::new();
                let mut seen = std::collections::BTreeSet::new();
                for &u in &ids {
                    for &e in &vert_elems[u as usize] {
                        if seen.insert(e) {
                            let el = &elems[e as usize];
                            if let Some(l) = el
                                .iter()
                                .map(|&g| local(g).map(|x| x as u32))
                                .collect::<Option<Vec<u32>>>()
                            {
                                sub_elems.push(l);
                            }
                        }
                    }
                }
                let sub_pts: Vec<Point> = ids.iter().map(|&g| points[g as usize]).collect();
                let src = local(v as u32).ok_or_else(|| {
                    LandmarkError::Parameter(format!("vertex {v} is missing from its own patch"))
                })?;
                let geo = match mesh {
                    MeshRef::Tri(_) => {
                        let f: Vec<[u32; 3]> =
                            sub_elems.iter().map(|e| [e[0], e[1], e[2]]).collect();
                        let m = spdeshape_mesh::TriMesh::new(sub_pts, f).map_err(|e| {
                            LandmarkError::Parameter(format!("patch of vertex {v}: {e}"))
                        })?;
                        spdeshape_descriptors::HeatGeodesics::for_tri_with(&m, &patch_geodesics())?
                    }
                    MeshRef::Tet(_) => {
                        let t: Vec<[u32; 4]> =
                            sub_elems.iter().map(|e| [e[0], e[1], e[2], e[3]]).collect();
                        let m = spdeshape_mesh::TetMesh::new(sub_pts, t).map_err(|e| {
                            LandmarkError::Parameter(format!("patch of vertex {v}: {e}"))
                        })?;
                        spdeshape_descriptors::HeatGeodesics::for_tet_with(&m, &patch_geodesics())?
                    }
                };
                let d = geo.distance(&[src])?;
                let mut ball: Vec<(u32, f64)> = ids
                    .iter()
                    .zip(&d)
                    .filter(|&(&g, &dist)| g as usize != v && dist <= r)
                    .map(|(&g, &dist)| (g, dist))
                    .collect();
                ball.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
                Ok(ball)
            })
            .collect();
        let g = spdeshape_descriptors::KnnGraph::from_directed(directed?);
        Ok(Neighbours {
            directed: g.directed,
            union: g.union,
        })
    }
}

/// Heat-method parameters for the small per-vertex patches of geodesic neighbourhoods:
/// `f64` factorizations, since each patch serves one source (mixed precision pays off only
/// on large meshes, where it shortens the factorization).
fn patch_geodesics() -> spdeshape_descriptors::GeodesicParams {
    spdeshape_descriptors::GeodesicParams {
        precision: spdeshape_descriptors::GeodesicPrecision::Double,
        ..Default::default()
    }
}
