use spdeshape_fem::{assemble_tet, assemble_tri, FemParams};
use spdeshape_mesh::shapes;
use spdeshape_spectrum::{smallest_eigenpairs, EigenParams};

#[test]
fn quick_cube() {
    let m = shapes::kuhn_box([12, 12, 12], [1.0, 1.0, 1.0]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let t = std::time::Instant::now();
    let (s, info) = smallest_eigenpairs(&ops, &EigenParams { k: 20, ..Default::default() }, &mut |_, _| {}).unwrap();
    eprintln!("{:?} {:?}", t.elapsed(), info);
    eprintln!("{:?}", s.values);
    let sp = shapes::icosphere(4, 1.0);
    let ops = assemble_tri(&sp, &FemParams::default()).unwrap();
    let (s, info) = smallest_eigenpairs(&ops, &EigenParams { k: 25, ..Default::default() }, &mut |_, _| {}).unwrap();
    eprintln!("{:?}", info);
    eprintln!("{:?}", s.values);
}
