"""Reads files written by spdeshape with the tools people use (meshio, nibabel, numpy) and
prints what they see as JSON, for crates/cli/tests/interop.rs to compare.

usage: check.py KIND PATH [OUT]   (KIND: meshio | meshio-rewrite | gifti | fs-surf | fs-curv | npy)
meshio-rewrite reads PATH with meshio and writes OUT with meshio's defaults (for VTU:
binary, zlib-compressed), so that spdeshape's reading of meshio's output is tested too.
"""
import json, sys

kind, path = sys.argv[1], sys.argv[2]
out = {}
if kind == "meshio":
    import meshio
    m = meshio.read(path)
    out["points"] = m.points.tolist()
    out["cells"] = [[c.type, c.data.tolist()] for c in m.cells]
    out["point_data"] = {k: v.tolist() for k, v in m.point_data.items()}
    out["cell_data"] = {k: [a.tolist() for a in v] for k, v in m.cell_data.items()}
elif kind == "meshio-rewrite":
    import meshio
    m = meshio.read(path)
    meshio.write(sys.argv[3], m)
    out["written"] = sys.argv[3]
elif kind == "gifti":
    import nibabel as nib
    img = nib.load(path)
    out["arrays"] = [
        {"intent": nib.nifti1.intent_codes.label[d.intent], "dtype": str(d.data.dtype),
         "data": d.data.tolist(), "meta": dict(d.meta)}
        for d in img.darrays
    ]
elif kind == "fs-surf":
    from nibabel.freesurfer import read_geometry
    coords, faces, info = read_geometry(path, read_metadata=True)
    out["points"] = coords.tolist()
    out["faces"] = faces.tolist()
    out["volume_info"] = {k: (v.tolist() if hasattr(v, "tolist") else v) for k, v in info.items()}
elif kind == "fs-curv":
    from nibabel.freesurfer import read_morph_data
    out["values"] = read_morph_data(path).tolist()
elif kind == "npy":
    import numpy as np
    a = np.load(path)
    out["dtype"] = str(a.dtype)
    out["values"] = a.tolist()
elif kind == "write-annot":
    # nibabel writes an annotation (new format) of 12 vertices in 3 regions and one vertex
    # in none; the labels and names it reads back are printed for the comparison.
    import numpy as np
    from nibabel.freesurfer import read_annot, write_annot
    labels = np.array([0, 0, 1, 1, 2, 2, 2, -1, 0, 1, 2, 0], dtype=np.int32)
    ctab = np.array([[25, 5, 25, 0], [220, 20, 10, 0], [20, 30, 140, 0]], dtype=np.int32)
    write_annot(path, labels, ctab, [b"bankssts", b"caudalanteriorcingulate", b"cuneus"])
    back, _, names = read_annot(path)
    out["labels"] = back.tolist()
    out["names"] = [n.decode() for n in names]
elif kind == "write-label-gii":
    # nibabel writes a GIFTI label file: key 0 "???" (no region), keys 3 and 7 named.
    import numpy as np
    import nibabel as nib
    table = nib.gifti.GiftiLabelTable()
    for key, name, rgba in [(0, "???", (0, 0, 0, 0)), (3, "precentral", (0.2, 0.4, 0.6, 1)), (7, "insula", (1, 0.8, 0, 1))]:
        lab = nib.gifti.GiftiLabel(key, *rgba)
        lab.label = name
        table.labels.append(lab)
    keys = np.array([3, 3, 7, 0, 7, 3], dtype=np.int32)
    img = nib.gifti.GiftiImage(labeltable=table)
    img.add_gifti_data_array(nib.gifti.GiftiDataArray(keys, intent="NIFTI_INTENT_LABEL", datatype="NIFTI_TYPE_INT32"))
    nib.save(img, path)
    out["keys"] = keys.tolist()
print(json.dumps(out))
