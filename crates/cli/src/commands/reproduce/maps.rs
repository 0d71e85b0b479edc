//! The map part of `reproduce`: the mapping crate's results turned into report data (Tables
//! 3–5, §4 margins, the surfaces of Figs. 4, 8 and 9).

use anyhow::Result;
use fuzzymap_arm::Arm;
use fuzzymap_experiment::SetupId;
use fuzzymap_mapping::{Domain, Element, ElementMap, ExactPoint, MapSet, MappingReport, Matrix};
use fuzzymap_report::{MapRow, MapSurfaces, MapTable, StabilityRow, Surface};

/// Label of a setup's tables ([`fuzzymap_experiment::SETUPS`]; the name itself if unknown).
pub(super) fn setup_label(setup: &str) -> String {
    SetupId::from_key(setup).map_or_else(|| setup.into(), |s| s.info().label.into())
}

/// Short label of a setup's matrix for the figure panels.
fn panel_label(setup: &str, m: Matrix) -> String {
    match SetupId::from_key(setup) {
        Some(SetupId::Structured) | None => format!("{setup} {}", matrix_label(m)),
        Some(s) => s.info().panel_label.into(),
    }
}

fn matrix_label(m: Matrix) -> &'static str {
    match m {
        Matrix::Jt => "Jᵀ",
        Matrix::BJinv => "B·J⁻¹",
    }
}

fn matrix_unit(m: Matrix) -> &'static str {
    match m {
        Matrix::Jt => "m",
        Matrix::BJinv => "kg m",
    }
}

/// Inputs, MFs per input, input MF type and output type of one map.
fn layout(map: &ElementMap) -> (String, String, String, String) {
    let l = map.layout();
    let mfs: Vec<String> = l.mfs.iter().map(ToString::to_string).collect();
    let mfs = if mfs.len() == 1 {
        mfs.concat()
    } else {
        format!("[{}]", mfs.join(" "))
    };
    (
        l.inputs.join(" and "),
        mfs,
        l.input_mf.unwrap_or("—").into(),
        l.output.unwrap_or("—").into(),
    )
}

/// One table per trained setup: per element errors, and for a structured setup also the
/// errors of the rebuilt Jᵀ and B·J⁻¹.
pub(super) fn map_tables(maps: &MapSet, report: &MappingReport) -> Vec<MapTable> {
    let mut out = Vec::new();
    for s in &report.setups {
        let mut rows = Vec::new();
        if let Some(trained) = maps.setup(&s.name) {
            for map in &trained.maps {
                let Some(e) = s.errors.get(&map.element) else {
                    continue;
                };
                let (inputs, mfs, input_mf, output_mf) = layout(map);
                rows.push(MapRow {
                    element: map.element.name().to_owned(),
                    inputs,
                    mfs,
                    input_mf,
                    output_mf,
                    max_abs_error: e.max_abs_error,
                    rms_error: e.rms_error,
                    max_rel_error: e.max_rel_error,
                    paper_error: None,
                });
            }
        }
        for (m, errs) in &s.rebuilt {
            for (name, e) in errs {
                rows.push(MapRow {
                    element: format!("{} {name}", matrix_label(*m)),
                    inputs: "rebuilt with measured θ".into(),
                    mfs: "—".into(),
                    input_mf: "—".into(),
                    output_mf: "—".into(),
                    max_abs_error: e.max_abs_error,
                    rms_error: e.rms_error,
                    max_rel_error: e.max_rel_error,
                    paper_error: None,
                });
            }
        }
        out.push(MapTable {
            setup: s.name.clone(),
            title: setup_label(&s.name),
            paper_table: None,
            rows,
        });
    }
    out
}

fn polar_text((angle, radius): (f64, f64)) -> String {
    format!("θ = {:.1}°, r = {radius:.3} m", angle.to_degrees())
}

/// The §4 margins of every setup, over the domain and along the trajectory.
pub(super) fn stability_rows(report: &MappingReport) -> Vec<StabilityRow> {
    let mut out = Vec::new();
    for s in &report.setups {
        for m in &s.margins {
            let psi = match m.matrix {
                Matrix::Jt => "Ψ2",
                Matrix::BJinv => "Ψ1",
            };
            let traj = s.trajectory_margins.iter().find(|t| t.matrix == m.matrix);
            out.push(StabilityRow {
                setup: s.name.clone(),
                term: format!("{psi} ({})", matrix_label(m.matrix)),
                margin_domain: m.min_eig,
                worst_domain: polar_text(m.worst),
                margin_trajectory: traj.map(|t| t.min_eig),
                worst_trajectory: traj.map_or_else(|| "—".into(), |t| polar_text(t.worst)),
            });
        }
    }
    out
}

/// The figure grid over the domain: angles (rad), radii (m); the checking grid of the error
/// tables, so that the heat maps show the tables' maxima.
fn fig_grid(domain: &Domain) -> (Vec<f64>, Vec<f64>) {
    domain.axes(domain.eval_points)
}

fn surface(title: String, m: Matrix, angles: &[f64], radii: &[f64], z: Vec<f64>) -> Surface {
    Surface {
        title,
        unit: matrix_unit(m).into(),
        angle_deg: angles.iter().map(|a| a.to_degrees()).collect(),
        radius_m: radii.to_vec(),
        z,
    }
}

/// Fig. 4's exact surfaces and Figs. 8–9's mapped ones, on the figure grid.
///
/// # Errors
/// A point of the domain the arm cannot reach, or a map that fails to evaluate.
pub(super) fn surfaces(
    arm: &Arm<f64>,
    domain: &Domain,
    maps: &MapSet,
) -> Result<(Vec<Surface>, Vec<MapSurfaces>)> {
    let (angles, radii) = fig_grid(domain);
    let mut points = Vec::with_capacity(angles.len() * radii.len());
    for &r in &radii {
        for &a in &angles {
            points.push(ExactPoint::new(arm, domain.elbow, a, r)?);
        }
    }
    let exact_z =
        |m: Matrix, e: Element| -> Vec<f64> { points.iter().map(|p| e.of(&p.matrix(m))).collect() };
    let mut exact = Vec::new();
    for m in [Matrix::Jt, Matrix::BJinv] {
        for name in Element::ALL {
            let title = format!("{} {name}", matrix_label(m));
            exact.push(surface(title, m, &angles, &radii, exact_z(m, name)));
        }
    }
    let mut mapped = Vec::new();
    for s in &maps.setups {
        for &m in s.kind.matrices() {
            let mut values = Vec::with_capacity(points.len());
            for p in &points {
                values.push(s.mapped(m, p.angle, p.radius)?.map(|(v, _)| v));
            }
            let mut elements = Vec::new();
            for name in Element::ALL {
                let z = values
                    .iter()
                    .map(|v| v.as_ref().map_or(f64::NAN, |v| name.of(v)))
                    .collect();
                let title = format!("{} {name}", matrix_label(m));
                elements.push((
                    surface(name.name().to_owned(), m, &angles, &radii, z),
                    surface(title, m, &angles, &radii, exact_z(m, name)),
                ));
            }
            let label = panel_label(&s.name, m);
            mapped.push(MapSurfaces {
                setup: s.name.clone(),
                matrix: m.as_str().into(),
                label,
                elements,
            });
        }
    }
    Ok((exact, mapped))
}
