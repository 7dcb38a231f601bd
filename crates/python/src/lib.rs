//! The native half of the `spdeshape` Python package (`spdeshape._core`): each function
//! takes numpy arrays or a Python `Mesh`, releases the GIL for the work, and returns numpy
//! arrays, tuples and dicts. The Python half (`python/spdeshape/`) gives them their
//! documented signatures, converters (nibabel, trimesh, LaPy, scipy.sparse) and the
//! scikit-learn transformer; docs/python.md is the reference.
use pyo3::prelude::*;

mod cohort;
mod collection;
mod convert;
mod cortex;
mod error;
mod gp;
mod io;
mod picture;
mod progress;
mod shape;
mod spectral;

/// The native module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(io::read, m)?)?;
    m.add_function(wrap_pyfunction!(io::write, m)?)?;
    m.add_function(wrap_pyfunction!(io::repair, m)?)?;
    m.add_function(wrap_pyfunction!(io::info, m)?)?;
    m.add_function(wrap_pyfunction!(io::set_max_memory, m)?)?;
    m.add_function(wrap_pyfunction!(io::write_fields, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::operators, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::eigenpairs, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::hks, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::sihks, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::wks, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::siwks, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::siwks_distance, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::geodesic, m)?)?;
    m.add_function(wrap_pyfunction!(spectral::curvatures, m)?)?;
    m.add_function(wrap_pyfunction!(cortex::heat_field, m)?)?;
    m.add_function(wrap_pyfunction!(cortex::thickness, m)?)?;
    m.add_function(wrap_pyfunction!(cortex::thfs, m)?)?;
    m.add_function(wrap_pyfunction!(cortex::gm_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(cortex::subject, m)?)?;
    m.add_function(wrap_pyfunction!(shape::landmarks, m)?)?;
    m.add_function(wrap_pyfunction!(shape::ac_curves, m)?)?;
    m.add_function(wrap_pyfunction!(shape::pca, m)?)?;
    m.add_function(wrap_pyfunction!(shape::shape_feature, m)?)?;
    m.add_function(wrap_pyfunction!(shape::cross_validate, m)?)?;
    m.add_function(wrap_pyfunction!(shape::fit_scores, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::cohort_run, m)?)?;
    m.add_function(wrap_pyfunction!(collection::shapes_run, m)?)?;
    m.add_function(wrap_pyfunction!(collection::shapes_classify, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::cohort_summary, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::cohort_classify, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::cohort_features, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::cohort_manifest, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::cohort_stats, m)?)?;
    m.add_function(wrap_pyfunction!(cohort::simulate_cohort, m)?)?;
    m.add_function(wrap_pyfunction!(gp::gp_cross_validate, m)?)?;
    m.add_function(wrap_pyfunction!(gp::gp_train, m)?)?;
    m.add_function(wrap_pyfunction!(gp::gp_predict, m)?)?;
    m.add_function(wrap_pyfunction!(picture::render, m)?)?;
    m.add_function(wrap_pyfunction!(picture::view, m)?)?;
    Ok(())
}
