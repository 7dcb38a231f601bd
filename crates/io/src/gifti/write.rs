//! Writing GIFTI: coordinates, triangles and per-vertex arrays as FLOAT32 when every value
//! is exactly a float32, else FLOAT64; ASCII, Base64Binary or GZipBase64Binary.
use super::*;

pub(crate) fn md_xml(entries: &[(String, String)], indent: &str) -> String {
    let mut s = format!("{indent}<MetaData>\n");
    for (k, v) in entries {
        s.push_str(&format!(
            "{indent}  <MD><Name><![CDATA[{}]]></Name><Value><![CDATA[{}]]></Value></MD>\n",
            cdata(k),
            cdata(v)
        ));
    }
    s.push_str(&format!("{indent}</MetaData>\n"));
    s
}

pub(crate) fn cdata(s: &str) -> String {
    s.replace("]]>", "]]]]><![CDATA[>")
}

pub(crate) struct Out<'a> {
    intent: &'a str,
    dims: Vec<usize>,
    data: OutData<'a>,
    meta: Vec<(String, String)>,
    transform: Option<[String; 3]>,
}

pub(crate) enum OutData<'a> {
    F(Vec<f64>),
    FRef(&'a [f64]),
    I(Vec<i32>),
}

pub(crate) fn encode_array(a: &Out<'_>, encoding: Encoding) -> String {
    let vals_f: Option<&[f64]> = match &a.data {
        OutData::F(v) => Some(v),
        OutData::FRef(v) => Some(v),
        OutData::I(_) => None,
    };
    let f32_exact = vals_f
        .map(|v| v.iter().all(|&x| (x as f32) as f64 == x || x.is_nan()))
        .unwrap_or(false);
    let ty = match (&a.data, f32_exact) {
        (OutData::I(_), _) => "NIFTI_TYPE_INT32",
        (_, true) => "NIFTI_TYPE_FLOAT32",
        _ => "NIFTI_TYPE_FLOAT64",
    };
    let enc = match encoding {
        Encoding::Ascii => "ASCII",
        Encoding::Binary | Encoding::BinaryBigEndian => "Base64Binary",
        Encoding::Default => "GZipBase64Binary",
    };
    let mut s = format!(
        "  <DataArray Intent=\"{}\" DataType=\"{ty}\" ArrayIndexingOrder=\"RowMajorOrder\" Dimensionality=\"{}\"",
        a.intent,
        a.dims.len()
    );
    for (k, d) in a.dims.iter().enumerate() {
        s.push_str(&format!(" Dim{k}=\"{d}\""));
    }
    s.push_str(&format!(" Encoding=\"{enc}\" Endian=\"LittleEndian\" ExternalFileName=\"\" ExternalFileOffset=\"\">\n"));
    s.push_str(&md_xml(&a.meta, "    "));
    if let Some([ds, ts, m]) = &a.transform {
        s.push_str(&format!(
            "    <CoordinateSystemTransformMatrix>\n      <DataSpace><![CDATA[{}]]></DataSpace>\n      <TransformedSpace><![CDATA[{}]]></TransformedSpace>\n      <MatrixData>{}</MatrixData>\n    </CoordinateSystemTransformMatrix>\n",
            cdata(ds), cdata(ts), escape(m)
        ));
    }
    s.push_str("    <Data>");
    if enc == "ASCII" {
        let mut t = String::new();
        match &a.data {
            OutData::I(v) => {
                for (i, x) in v.iter().enumerate() {
                    t.push_str(&x.to_string());
                    t.push(if (i + 1) % a.dims.get(1).copied().unwrap_or(1) == 0 {
                        '\n'
                    } else {
                        ' '
                    });
                }
            }
            _ => {
                let v = vals_f.unwrap_or(&[]);
                for (i, x) in v.iter().enumerate() {
                    if f32_exact {
                        t.push_str(&format!("{:?}", *x as f32));
                    } else {
                        crate::fmt_f64(*x, &mut t);
                    }
                    t.push(if (i + 1) % a.dims.get(1).copied().unwrap_or(1) == 0 {
                        '\n'
                    } else {
                        ' '
                    });
                }
            }
        }
        s.push_str(&t);
    } else {
        let mut raw = Vec::new();
        match &a.data {
            OutData::I(v) => v
                .iter()
                .for_each(|x| raw.extend_from_slice(&x.to_le_bytes())),
            _ => {
                for x in vals_f.unwrap_or(&[]) {
                    if f32_exact {
                        raw.extend_from_slice(&(*x as f32).to_le_bytes());
                    } else {
                        raw.extend_from_slice(&x.to_le_bytes());
                    }
                }
            }
        }
        if enc == "GZipBase64Binary" {
            use std::io::Write;
            let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
            let _ = z.write_all(&raw);
            raw = z.finish().unwrap_or_default();
        }
        s.push_str(&base64::engine::general_purpose::STANDARD.encode(&raw));
    }
    s.push_str("</Data>\n  </DataArray>\n");
    s
}

pub(crate) fn field_arrays(fields: &Fields) -> Vec<Out<'_>> {
    fields
        .iter()
        .map(|f| {
            let rows = f.values.rows();
            let d = f.values.dim();
            let dims = if d == 1 { vec![rows] } else { vec![rows, d] };
            let data = if f.integer
                && f.values
                    .as_slice()
                    .iter()
                    .all(|x| x.fract() == 0.0 && x.abs() < 2.1e9)
            {
                OutData::I(f.values.as_slice().iter().map(|&x| x as i32).collect())
            } else {
                OutData::FRef(f.values.as_slice())
            };
            let intent = match (&f.values, matches!(data, OutData::I(_))) {
                (FieldValues::Vector { .. }, _) => "NIFTI_INTENT_VECTOR",
                (_, true) => "NIFTI_INTENT_LABEL",
                _ => "NIFTI_INTENT_SHAPE",
            };
            Out {
                intent,
                dims,
                data,
                meta: vec![("Name".into(), f.name.clone())],
                transform: None,
            }
        })
        .collect()
}

pub(crate) fn write(data: &Data, encoding: Encoding) -> Result<Vec<u8>> {
    let mut arrays: Vec<Out<'_>> = Vec::new();
    let mut file_md = Vec::new();
    if let Data::Tet(_) = data {
        return Err(Error::cannot_hold("GIFTI cannot store tetrahedra; write a tetrahedral mesh as .vtu, .vtk, .mesh or TetGen .node/.ele"));
    }
    if let Some(md) = data.metadata() {
        let (v, f, _) = parts(data);
        let mut pmeta = Vec::new();
        let mut transform: Option<[String; 3]> = None;
        for (k, val) in md {
            if let Some(rest) = k.strip_prefix("gifti:pointset:") {
                if let Some(t) = rest.strip_prefix("transform:") {
                    let tr = transform.get_or_insert_with(|| {
                        [
                            "NIFTI_XFORM_UNKNOWN".into(),
                            "NIFTI_XFORM_UNKNOWN".into(),
                            "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1".into(),
                        ]
                    });
                    match t {
                        "DataSpace" => tr[0] = val.clone(),
                        "TransformedSpace" => tr[1] = val.clone(),
                        "MatrixData" => tr[2] = val.clone(),
                        _ => {}
                    }
                } else {
                    pmeta.push((rest.to_string(), val.clone()));
                }
            } else if let Some(rest) = k.strip_prefix("gifti:") {
                file_md.push((rest.to_string(), val.clone()));
            }
        }
        freesurfer_to_volgeom(md, &mut pmeta);
        arrays.push(Out {
            intent: "NIFTI_INTENT_POINTSET",
            dims: vec![v.len(), 3],
            data: OutData::F(v.iter().flatten().copied().collect()),
            meta: pmeta,
            transform: Some(transform.unwrap_or_else(|| {
                [
                    "NIFTI_XFORM_UNKNOWN".into(),
                    "NIFTI_XFORM_UNKNOWN".into(),
                    "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1".into(),
                ]
            })),
        });
        if !f.is_empty() {
            arrays.push(Out {
                intent: "NIFTI_INTENT_TRIANGLE",
                dims: vec![f.len(), 3],
                data: OutData::I(f.iter().flatten().map(|&i| i as i32).collect()),
                meta: Vec::new(),
                transform: None,
            });
        }
    }
    arrays.extend(field_arrays(data.point_fields()));
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE GIFTI SYSTEM \"http://www.nitrc.org/frs/download.php/115/gifti.dtd\">\n");
    s.push_str(&format!(
        "<GIFTI Version=\"1.0\" NumberOfDataArrays=\"{}\">\n",
        arrays.len()
    ));
    s.push_str(&md_xml(&file_md, "  "));
    s.push_str("  <LabelTable/>\n");
    for a in &arrays {
        s.push_str(&encode_array(a, encoding));
    }
    s.push_str("</GIFTI>\n");
    Ok(s.into_bytes())
}

pub(crate) fn freesurfer_to_volgeom(md: &Metadata, pmeta: &mut Vec<(String, String)>) {
    if !md
        .get("freesurfer:valid")
        .is_some_and(|v| v.trim_start().starts_with('1'))
    {
        return;
    }
    let mut set = |k: &str, v: &str| match pmeta.iter_mut().find(|(n, _)| n == k) {
        Some(slot) => slot.1 = v.to_string(),
        None => pmeta.push((k.to_string(), v.to_string())),
    };
    for (key, names) in VOLGEOM.iter().copied().chain([("volume", VOLUME)]) {
        if let Some(v) = md.get(&format!("freesurfer:{key}")) {
            let parts: Vec<&str> = v.split_ascii_whitespace().collect();
            if parts.len() == 3 {
                for (n, p) in names.iter().zip(parts) {
                    set(n, p);
                }
            }
        }
    }
}
