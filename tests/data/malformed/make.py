"""Writes the malformed-file corpus (run once; the files are committed).

Each case is (file name, bytes, expected location or "-", expected message substring).
EXPECTED.tsv lists them for crates/io/tests/malformed.rs.
"""
import base64, struct, zlib

cases = []
def case(name, data, loc, msg):
    if isinstance(data, str):
        data = data.encode()
    open(name, "wb").write(data)
    cases.append((name, loc, msg))

T = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n"
case("off_count_small.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "line 2", "announces 4 vertices")
case("off_truncated.off", "OFF\n2 0 0\n0.000000 0.000000 0.000000\n1.0000 0.0", "line 4", "ends while reading vertex 1 coordinate")
case("off_count.off", "OFF\n1000000000 0 0\n0 0 0\n", "line 2", "announces 1000000000 vertices")
case("off_nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "line 4", "vertex 1 coordinate is not a finite number")
case("off_index.off", T + "3 0 1 3\n", "line 6", "face 0 corner 2 refers to vertex 3")
case("off_text.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "line 4", "expected a number (vertex 1 coordinate), found \"x\"")
case("off_repeat.off", T + "3 0 0 1\n", "-", "triangle 0 uses a vertex twice")
case("off_header.off", "PLY\n3 1 0\n", "line 1", "expected \"OFF\" or a vertex count")
case("obj_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4", "face 0 corner 2 (OBJ index 4) refers to vertex 3")
case("obj_syntax.obj", "v 0 0 zz\n", "line 1", "expected a vertex coordinate, found \"zz\"")
case("obj_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4", "OBJ index 0")
case("ply_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "line 4", "no end_header line")
case("ply_encoding.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "line 2", "binary_middle_endian")
hdr = "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
case("ply_count.ply", hdr.format(100000000).encode() + b"\0" * 24, "line 3", "announces 100000000 \"vertex\" elements")
case("ply_short.ply", hdr.format(3).encode() + struct.pack("<5f", 0, 0, 0, 1, 0), "line 3", "announces 3 \"vertex\" elements")
fh = hdr.format(3).replace("end_header", "element face 1\nproperty list uchar int vertex_indices\nend_header").encode()
case("ply_trunc.ply", fh + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\x03" + struct.pack("<2i", 0, 1), "byte %d" % (len(fh) + 45), "ends while reading face 0 property vertex_indices")
case("ply_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", "line 13", "face 0 corner 2 refers to vertex 9")
case("ply_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n", "line 4", "expected a PLY type")
case("stl_count.stl", b"\0" * 80 + struct.pack("<I", 1000000) + b"\0" * 50, "byte 80", "announces 1000000 binary STL facets")
case("stl_ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\nendloop\n", "line 6", "expected a number (facet 0 corner 1)")
case("stl_short.stl", b"\x01\x02\x03", "byte 0", "binary STL header")
case("vtk_encoding.vtk", "# vtk DataFile Version 3.0\nx\nUTF16\nDATASET UNSTRUCTURED_GRID\n", "line 3", "VTK file type \"UTF16\"")
case("vtk_points.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 1000000 float\n0 0 0\n", "line 5", "announces 3000000 POINTS")
grid = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
case("vtk_celltype.vtk", grid + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n42\n", "-", "cell 0 has VTK type 42")
case("vtk_index.vtk", grid + "CELLS 1 4\n3 0 1 7\nCELL_TYPES 1\n5\n", "line 7", "cell 0 entry 2 refers to vertex 7")
case("vtk_binary.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n" + "\0" * 20, "byte 77", "announces 9 POINTS")
case("vtu_xml.vtu", '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="1"</VTKFile>', "byte", "expected well-formed XML")
vtu = '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian"{}><UnstructuredGrid><Piece NumberOfPoints="1" NumberOfCells="0"><Points><DataArray type="Float64" NumberOfComponents="3" format="{}">{}</DataArray></Points></Piece></UnstructuredGrid></VTKFile>\n'
case("vtu_base64.vtu", vtu.format("", "binary", "!!!!not base64"), "byte", "the base64 data is damaged")
case("vtu_compressor.vtu", vtu.format(' compressor="vtkLZ4DataCompressor"', "binary", "AAAA"), "byte", "vtkLZ4DataCompressor")
case("vtu_short.vtu", vtu.format("", "ascii", "0 0"), "byte", "ends while reading an ascii array of 3 values")
case("vtu_type.vtu", vtu.format("", "ascii", "0 0 0").replace("Float64", "Float128"), "byte", "VTU data type \"Float128\"")
case("medit_keyword.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 0 0\nFoo\n", "line 6", "expected a MEDIT keyword")
case("medit_index.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 5 0\nEnd\n", "line 11", "Tetrahedra 0 corner 3 (1-based 5) refers to vertex 4")
case("medit_count.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n99999999\n0 0 0 0\n", "line 4", "announces 99999999 vertices")
case("tetgen_count.node", "100000000 3 0 0\n0 0 0 0\n", "line 1", "announces 100000000 nodes")
case("tetgen_index.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n", "-", "")
open("tetgen_index.ele", "w").write("1 4 0\n0 0 1 2 9\n")
cases.append(("tetgen_index.ele", "line 2", "tet 0 corner 3 (file index 9) refers to vertex 9"))
cases.pop(-2)  # the .node file alone is valid
def fs(nv, nf, verts, faces, tail=b""):
    b = b"\xff\xff\xfe" + b"created by test\n\n" + struct.pack(">ii", nv, nf)
    b += struct.pack(">%df" % len(verts), *verts) + struct.pack(">%di" % len(faces), *faces)
    return b + tail
case("fs_magic.pial", b"\x00\x01\x02" + b"\0" * 40, "byte 0", "magic FF FF FE")
case("fs_count.white", fs(100000000, 0, [], []), "byte 28", "announces 100000000 vertices")
case("fs_nan.pial", fs(3, 1, [0, 0, 0, float("nan"), 0, 0, 0, 1, 0], [0, 1, 2]), "byte 40", "vertex 1 is not a finite number")
case("fs_index.pial", fs(3, 1, [0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 5]), "byte 72", "face 0 corner 2 refers to vertex 5")
case("fs_trunc.pial", fs(3, 1, [0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 2])[:-6], "byte 28", "bytes of vertices and faces")
case("fs_curv.thickness", b"\xff\xff\xff" + struct.pack(">iii", 3, 0, 2), "byte 3", "2 values per vertex")
case("fs_curvcount.thickness", b"\xff\xff\xff" + struct.pack(">iii", 99999, 0, 1) + b"\0" * 8, "byte 15", "announces 99999 values")
gii = '<?xml version="1.0" encoding="UTF-8"?>\n<GIFTI Version="1.0" NumberOfDataArrays="1">\n<DataArray Intent="NIFTI_INTENT_POINTSET" DataType="{}" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="{}" Dim1="3" Encoding="{}" Endian="LittleEndian"><Data>{}</Data></DataArray>\n</GIFTI>\n'
case("gifti_encoding.gii", gii.format("NIFTI_TYPE_FLOAT32", 1, "Base32", "0 0 0"), "byte 84", "GIFTI Encoding \"Base32\"")
case("gifti_dims.gii", gii.format("NIFTI_TYPE_FLOAT32", 5, "ASCII", "0 0 0 1 0 0"), "byte", "expected 15 values (the product of the Dims), found 6 values")
case("gifti_zlib.gii", gii.format("NIFTI_TYPE_FLOAT32", 1, "GZipBase64Binary", base64.b64encode(b"not zlib at all").decode()), "byte", "the zlib data is damaged")
case("gifti_datatype.gii", gii.format("NIFTI_TYPE_COMPLEX64", 1, "ASCII", "0 0 0"), "byte 84", "GIFTI DataType \"NIFTI_TYPE_COMPLEX64\"")
case("gifti_nan.gii", gii.format("NIFTI_TYPE_FLOAT32", 2, "ASCII", "0 0 0 NaN 1 1"), "byte 84", "vertex 1 is not a finite number")
case("gifti_bytes.gii", gii.format("NIFTI_TYPE_FLOAT32", 2, "Base64Binary", base64.b64encode(struct.pack("<5f", 0, 0, 0, 1, 1)).decode()), "byte", "expected 6 values of 4 bytes")
case("gifti_truncated.gii", gii.format("NIFTI_TYPE_FLOAT32", 1, "ASCII", "0 0 0")[:150], "byte", "truncated")
case("gifti_bomb.gii", gii.format("NIFTI_TYPE_FLOAT32", 1, "GZipBase64Binary", base64.b64encode(zlib.compress(b"\0" * 10000000)).decode()), "byte", "expected 3 values of 4 bytes")
case("xyz_cols.xyz", "0 0 0\n1 2 3 4\n", "line 2", "expected 3 (x y z) or 6 (x y z nx ny nz) numbers")
case("xyz_inf.xyz", "inf 0 0\n", "line 1", "point 0 value 0 is not a finite number")
def npy(descr, shape, data):
    h = "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (descr, shape)
    h += " " * ((64 - (10 + len(h) + 1) % 64) % 64) + "\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(h)) + h.encode() + data
case("npy_shape.npy", npy("<f8", "(1000000,)", b"\0" * 16), "byte 128", "announces 1000000 values")
case("npy_dtype.npy", npy("<c16", "(1,)", b"\0" * 16), "byte 10", ".npy dtype \"<c16\"")
case("npy_magic.npy", b"NUMPY\x93 not really", "byte 0", "the .npy magic")
case("npy_3d.npy", npy("<f8", "(1, 1, 1)", b"\0" * 8), "-", "the shape is [1, 1, 1]")
case("tsv_cols.tsv", "a\tb\n1\t2\n3\n", "line 3", "expected 2 tab-separated values")
case("tsv_num.tsv", "a\nfoo\n", "line 2", "expected a number in column \"a\", found \"foo\"")
case("gz_damaged.gii.gz", b"\x1f\x8b\x08\x00" + b"junk" * 10, "-", "the gzip stream is damaged")
case("unknown.dat", b"\x00\x01 nothing to see", "-", "cannot tell the format")

with open("EXPECTED.tsv", "w") as f:
    f.write("file\tlocation\tmessage\n")
    for name, loc, msg in cases:
        f.write(f"{name}\t{loc}\t{msg}\n")
print(len(cases), "cases")
