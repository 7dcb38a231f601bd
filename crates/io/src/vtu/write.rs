//! Writing VTU: ASCII or base64 `DataArray`s, point and cell data, field data.
use super::*;

pub(crate) fn data_array(
    s: &mut String,
    name: &str,
    ty: &str,
    nc: usize,
    vals: &[f64],
    int: bool,
    encoding: Encoding,
) {
    let fmt = if encoding == Encoding::Ascii {
        "ascii"
    } else {
        "binary"
    };
    // Scalars carry no NumberOfComponents, as VTK writes them (meshio then reads a 1-D array).
    let comps = if nc == 1 {
        String::new()
    } else {
        format!(" NumberOfComponents=\"{nc}\"")
    };
    s.push_str(&format!(
        "        <DataArray type=\"{ty}\" Name=\"{}\"{comps} format=\"{fmt}\">\n",
        escape(name)
    ));
    if fmt == "ascii" {
        s.push_str("          ");
        for (i, x) in vals.iter().enumerate() {
            if i > 0 {
                s.push(' ');
            }
            if int {
                s.push_str(&(*x as i64).to_string());
            } else {
                crate::fmt_f64(*x, s);
            }
        }
    } else {
        let mut bytes = Vec::with_capacity(vals.len() * 8);
        for x in vals {
            match ty {
                "UInt8" => bytes.push(*x as u8),
                "Int32" => bytes.extend_from_slice(&(*x as i32).to_le_bytes()),
                "Int64" => bytes.extend_from_slice(&(*x as i64).to_le_bytes()),
                _ => bytes.extend_from_slice(&x.to_le_bytes()),
            }
        }
        let e = base64::engine::general_purpose::STANDARD;
        s.push_str("          ");
        s.push_str(&e.encode((bytes.len() as u64).to_le_bytes()));
        s.push_str(&e.encode(&bytes));
    }
    s.push_str("\n        </DataArray>\n");
}

pub(crate) fn write_fields(s: &mut String, tag: &str, fields: &Fields, encoding: Encoding) {
    s.push_str(&format!("      <{tag}>\n"));
    for f in fields {
        let int = f.integer
            && f.values
                .as_slice()
                .iter()
                .all(|x| x.fract() == 0.0 && x.abs() < 2.1e9);
        data_array(
            s,
            &f.name,
            if int { "Int32" } else { "Float64" },
            f.values.dim(),
            f.values.as_slice(),
            int,
            encoding,
        );
    }
    s.push_str(&format!("      </{tag}>\n"));
}

pub(crate) fn write(data: &Data, encoding: Encoding) -> Result<Vec<u8>> {
    need_vertices(data, "VTU")?;
    let (v, f, t) = parts(data);
    let (conn, k, ty): (Vec<f64>, usize, f64) = if !t.is_empty() {
        (t.iter().flatten().map(|&i| i as f64).collect(), 4, 10.0)
    } else if !f.is_empty() {
        (f.iter().flatten().map(|&i| i as f64).collect(), 3, 5.0)
    } else {
        ((0..v.len()).map(|i| i as f64).collect(), 1, 1.0)
    };
    let nc = conn.len() / k;
    let mut s = String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
    if let Some(md) = data.metadata().filter(|m| !m.is_empty()) {
        s.push_str("    <FieldData>\n");
        for (k, v) in md {
            let codes: Vec<String> = v.bytes().map(|b| b.to_string()).collect();
            s.push_str(&format!(
                "      <DataArray type=\"UInt8\" Name=\"{}\" NumberOfTuples=\"{}\" format=\"ascii\">{}</DataArray>\n",
                crate::xml::escape(k),
                codes.len(),
                codes.join(" ")
            ));
        }
        s.push_str("    </FieldData>\n");
    }
    s.push_str(&format!(
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{nc}\">\n",
        v.len()
    ));
    write_fields(&mut s, "PointData", data.point_fields(), encoding);
    if let Some(cf) = element_fields(data) {
        write_fields(&mut s, "CellData", cf, encoding);
    }
    s.push_str("      <Points>\n");
    let coords: Vec<f64> = v.iter().flatten().copied().collect();
    data_array(&mut s, "Points", "Float64", 3, &coords, false, encoding);
    s.push_str("      </Points>\n      <Cells>\n");
    data_array(&mut s, "connectivity", "Int64", 1, &conn, true, encoding);
    let offsets: Vec<f64> = (1..=nc).map(|c| (c * k) as f64).collect();
    data_array(&mut s, "offsets", "Int64", 1, &offsets, true, encoding);
    data_array(&mut s, "types", "UInt8", 1, &vec![ty; nc], true, encoding);
    s.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    Ok(s.into_bytes())
}
