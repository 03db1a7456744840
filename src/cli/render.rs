//! `certify-grasp render`: an SVG picture of a planned region, in the manner of the paper's
//! figures 11 and 12: the object (orthographic view, faces in painter's order, translucent so
//! that contacts on hidden faces show), the four contact rectangles on their faces, and the
//! representative grasp's forces along lines that meet at the focus point.
//!
//! Drawing is display only: exact coordinates are rounded to `f64` here and nowhere else.

use super::{CliError, CliResult, Outcome};
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::num::Q;
use crate::regions::ranking::{PlanResult, RankedRegion};
use clap::Args;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// A plan directory (or its result.json).
    pub result: PathBuf,
    /// Where to write the SVG.
    #[arg(long)]
    pub svg: PathBuf,
    /// The rank of the region to draw (1 = best).
    #[arg(long, default_value_t = 1)]
    pub region: usize,
    /// View direction (from the eye towards the object), as `x,y,z` (default: the
    /// direction from which the four contact rectangles are seen least obliquely).
    /// Negative numbers are values: `--view -1,0,0`.
    #[arg(long, allow_hyphen_values = true)]
    pub view: Option<String>,
}

pub fn run(args: RenderArgs) -> CliResult {
    let path = if args.result.is_dir() {
        args.result.join("result.json")
    } else {
        args.result.clone()
    };
    let bytes = crate::io::read_bytes(&path, crate::io::JSON_CAP)?;
    let result: PlanResult = serde_json::from_slice(&bytes)
        .map_err(|e| -> CliError { format!("{}: {e}", crate::io::shown(&path)).into() })?;
    let region = result
        .regions
        .iter()
        .find(|r| r.rank == args.region)
        .ok_or_else(|| -> CliError {
            format!(
                "{}: no region of rank {} ({} regions)",
                crate::io::shown(&path),
                args.region,
                result.regions.len()
            )
            .into()
        })?;
    let object_path = resolve(&path, &result.manifest.object);
    let object = crate::plan::stages::load_object(&object_path)?;
    let view = match &args.view {
        Some(text) => parse_view(text)?,
        None => best_view(&object, region),
    };
    drawable(&object, region)
        .map_err(|e| -> CliError { format!("{}: {e}", crate::io::shown(&path)).into() })?;
    let svg = render_svg(&object, region, view);
    std::fs::write(&args.svg, svg)
        .map_err(|e| -> CliError { format!("{}: {e}", crate::io::shown(&args.svg)).into() })?;
    eprintln!(
        "wrote region {} of {} (faces {:?}) to {}; open it in a web browser",
        region.rank,
        result.regions.len(),
        region.faces,
        crate::io::shown(&args.svg)
    );
    Ok(Outcome::Success)
}

/// The object path of a result: as written if it exists from here, else relative to the
/// plan directory's parent.
fn resolve(result: &Path, object: &str) -> PathBuf {
    let direct = PathBuf::from(object);
    if direct.exists() {
        return direct;
    }
    let base = result
        .parent()
        .and_then(Path::parent)
        .unwrap_or(Path::new("."));
    base.join(object)
}

/// The view direction: three exact numbers, not all zero, scaled so that the largest is
/// +-1 before rounding (so `1e300,0,0` or `1e-300,1e-300,0` draw as well as `1,0,0`).
pub fn parse_view(text: &str) -> Result<[f64; 3], CliError> {
    let parts: Vec<Q> = text
        .split(',')
        .map(|p| Q::parse(p.trim()))
        .collect::<Result<_, _>>()
        .map_err(|e| -> CliError { format!("--view '{text}': {e}").into() })?;
    let [x, y, z] = parts.as_slice() else {
        return Err(format!("--view '{text}' is not x,y,z").into());
    };
    let largest = [x, y, z]
        .iter()
        .map(|c| c.abs())
        .max()
        .unwrap_or_else(Q::zero);
    let Some(scale) = largest.recip() else {
        return Err(
            format!("--view '{text}' is zero: a view direction is a non-zero x,y,z").into(),
        );
    };
    Ok([x, y, z].map(|c| (c * &scale).to_f64()))
}

/// The largest coordinate a picture may hold: its squares must stay finite in `f64`.
const DRAWABLE: f64 = 1e150;

/// Every point the picture uses, taken from the centre of mass (as [`Centred`] draws it),
/// rounds to an `f64` of at most [`DRAWABLE`] in absolute value (a result.json may hold any
/// exact number, and an infinity would draw as `NaN`).
pub fn drawable(object: &Object, region: &RankedRegion) -> Result<(), String> {
    let origin = &object.centre_of_mass;
    let exact = object.vertices.iter().map(|v| v.sub(origin));
    let recorded = region
        .contacts
        .iter()
        .chain(std::iter::once(&region.region.focus))
        .map(|p| Centred::vector(p).sub(origin));
    let directions = region.region.forces.iter().map(Centred::vector);
    let coordinates = exact.chain(recorded).chain(directions);
    match coordinates.flat_map(|v| v.0).find(|c| {
        let x = c.to_f64();
        x.is_nan() || x.abs() > DRAWABLE
    }) {
        Some(c) => Err(format!(
            "region {}: cannot draw the coordinate {} (from the centre of mass): beyond the \
             drawable range of 1e150",
            region.rank,
            c.to_f64()
        )),
        None => Ok(()),
    }
}

type P3 = [f64; 3];

fn approx(v: &Vec3) -> P3 {
    [v.0[0].to_f64(), v.0[1].to_f64(), v.0[2].to_f64()]
}

/// Object points in `f64` from the centre of mass, subtracted exactly before rounding: an
/// object far from the origin keeps its shape, and a translated object draws the same
/// picture.
struct Centred<'a> {
    origin: &'a Vec3,
}

impl<'a> Centred<'a> {
    fn of(object: &'a Object) -> Centred<'a> {
        Centred {
            origin: &object.centre_of_mass,
        }
    }

    fn point(&self, v: &Vec3) -> P3 {
        approx(&v.sub(self.origin))
    }

    fn recorded(&self, p: &crate::plan::record::Point) -> P3 {
        self.point(&Centred::vector(p))
    }

    /// A recorded point or direction as a 3-vector (missing coordinates are zero).
    fn vector(p: &crate::plan::record::Point) -> Vec3 {
        Vec3(std::array::from_fn(|k| {
            p.0.get(k).cloned().unwrap_or_else(Q::zero)
        }))
    }
}

fn approx_point(p: &crate::plan::record::Point) -> P3 {
    std::array::from_fn(|k| p.0.get(k).map(|q| q.to_f64()).unwrap_or(0.0))
}

fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: P3, b: P3) -> P3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: P3, s: f64) -> P3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: P3) -> P3 {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        scale(a, 1.0 / n)
    } else {
        a
    }
}

/// An orthographic camera: screen x, screen y (up), depth (towards the viewer).
struct Camera {
    right: P3,
    up: P3,
    towards_viewer: P3,
}

impl Camera {
    fn new(view: P3) -> Camera {
        let towards_viewer = unit(scale(view, -1.0));
        let world_up = if towards_viewer[2].abs() > 0.95 {
            [0.0, 1.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        let right = unit(cross(world_up, towards_viewer));
        let up = cross(towards_viewer, right);
        Camera {
            right,
            up,
            towards_viewer,
        }
    }

    fn screen(&self, p: P3) -> (f64, f64) {
        (dot(p, self.right), dot(p, self.up))
    }

    fn depth(&self, p: P3) -> f64 {
        dot(p, self.towards_viewer)
    }
}

/// Maps screen coordinates into the SVG canvas.
struct Canvas {
    min: (f64, f64),
    scale: f64,
    size: f64,
    margin: f64,
}

impl Canvas {
    fn fit(points: &[(f64, f64)], size: f64, margin: f64) -> Canvas {
        let mut lo = (f64::INFINITY, f64::INFINITY);
        let mut hi = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        for &(x, y) in points {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
        let extent = (hi.0 - lo.0).max(hi.1 - lo.1).max(1e-12);
        let scale = (size - 2.0 * margin) / extent;
        let centre_pad = (
            ((size - 2.0 * margin) - (hi.0 - lo.0) * scale) / 2.0,
            ((size - 2.0 * margin) - (hi.1 - lo.1) * scale) / 2.0,
        );
        Canvas {
            min: (lo.0 - centre_pad.0 / scale, lo.1 - centre_pad.1 / scale),
            scale,
            size,
            margin,
        }
    }

    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (
            self.margin + (x - self.min.0) * self.scale,
            self.size - self.margin - (y - self.min.1) * self.scale,
        )
    }
}

const FINGER_COLOURS: [&str; 4] = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"];

/// The SVG of `region` on `object`, seen along `view`.
pub fn render_svg(object: &Object, region: &RankedRegion, view: P3) -> String {
    let camera = Camera::new(view);
    let light = unit([0.3, 0.5, 1.0]);
    let at = Centred::of(object);
    let contacts: Vec<P3> = region.contacts.iter().map(|p| at.recorded(p)).collect();
    let focus = at.recorded(&region.region.focus);
    let forces: Vec<P3> = region.region.forces.iter().map(approx_point).collect();
    let size_of_object = object_extent(object);
    // Every point that must fit: object corners, contacts, focus point (if not too far).
    let mut fit: Vec<(f64, f64)> = object
        .vertices
        .iter()
        .map(|v| camera.screen(at.point(v)))
        .collect();
    let centre = [0.0; 3];
    let focus_visible = dot(sub(focus, centre), sub(focus, centre)).sqrt() < 3.0 * size_of_object;
    if focus_visible {
        fit.push(camera.screen(focus));
    }
    let canvas = Canvas::fit(&fit, 640.0, 48.0);
    let map = |p: P3| canvas.map(camera.screen(p));

    // One caption line more for tilted pyramids: their four axes take two lines.
    let height = if region.tilt.is_some() { 738 } else { 724 };
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"{height}\" \
         viewBox=\"0 0 640 {height}\" font-family=\"sans-serif\">"
    );
    let _ = writeln!(
        svg,
        "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" \
         markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\">\
         <path d=\"M0,0 L10,5 L0,10 z\" fill=\"context-stroke\"/></marker></defs>"
    );
    let _ = writeln!(
        svg,
        "<rect width=\"640\" height=\"{height}\" fill=\"white\"/>"
    );

    // Faces, far to near.
    let mut order: Vec<(f64, usize)> = object
        .faces
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let corners: Vec<P3> = f.corners.iter().map(|c| at.point(c)).collect();
            let mean = corners.iter().fold([0.0; 3], |acc, &c| add(acc, c));
            let mean = scale(mean, 1.0 / corners.len().max(1) as f64);
            (camera.depth(mean), i)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for &(_, index) in &order {
        let face = &object.faces[index];
        let outward = unit(scale(approx(&face.normal), -1.0));
        let front = dot(outward, camera.towards_viewer) > 0.0;
        let shade = 0.55 + 0.4 * dot(outward, light).max(0.0);
        let grey = (shade * 235.0) as u8;
        let points = polygon_points(face.corners.iter().map(|c| at.point(c)).map(&map));
        let (opacity, dash) = if front {
            ("0.55", "")
        } else {
            ("0.25", " stroke-dasharray=\"4 3\"")
        };
        let _ = writeln!(
            svg,
            "<polygon points=\"{points}\" fill=\"rgb({grey},{grey},{})\" fill-opacity=\"{opacity}\" \
             stroke=\"#333\" stroke-width=\"1\"{dash}/>",
            (shade * 250.0) as u8
        );
        if region.faces.contains(&index) {
            let corners: Vec<P3> = face.corners.iter().map(|c| at.point(c)).collect();
            let mean = corners.iter().fold([0.0; 3], |acc, &c| add(acc, c));
            let (x, y) = map(scale(mean, 1.0 / corners.len().max(1) as f64));
            let _ = writeln!(
                svg,
                "<text x=\"{x:.1}\" y=\"{y:.1}\" font-size=\"11\" fill=\"#555\">F{index}</text>"
            );
        }
    }

    // Contact rectangles.
    if let Some(b) = region.region.grasp_box() {
        for (i, &f) in region.faces.iter().enumerate() {
            let Some(face) = object.faces.get(f) else {
                continue;
            };
            let (a0, a1) = (&b.lower[2 * i], &b.upper[2 * i]);
            let (b0, b1) = (&b.lower[2 * i + 1], &b.upper[2 * i + 1]);
            let corners = [
                face.point(a0, b0),
                face.point(a1, b0),
                face.point(a1, b1),
                face.point(a0, b1),
            ];
            let points = polygon_points(corners.iter().map(|c| at.point(c)).map(&map));
            // A rectangle on a hidden face is drawn lighter, with a dashed outline.
            let outward = scale(approx(&face.normal), -1.0);
            let (opacity, dash) = if dot(outward, camera.towards_viewer) > 0.0 {
                ("0.6", "")
            } else {
                ("0.3", " stroke-dasharray=\"3 2\"")
            };
            let _ = writeln!(
                svg,
                "<polygon points=\"{points}\" fill=\"{c}\" fill-opacity=\"{opacity}\" \
                 stroke=\"{c}\" stroke-width=\"2\"{dash}/>",
                c = FINGER_COLOURS[i]
            );
        }
    }

    // Tilted sub-pyramids: each axis as a dotted arrow from its contact.
    let reach = 0.35 * size_of_object;
    if let Some(tilt) = &region.tilt {
        for (i, (&x, axis)) in contacts.iter().zip(&tilt.axes).enumerate() {
            let (x0, y0) = map(x);
            let (x1, y1) = map(add(x, scale(unit(approx_point(axis)), 0.6 * reach)));
            let _ = writeln!(
                svg,
                "<line x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" \
                 stroke=\"{}\" stroke-width=\"1.5\" stroke-dasharray=\"1 3\" \
                 marker-end=\"url(#arrow)\"/>",
                FINGER_COLOURS[i % 4]
            );
        }
    }

    // Lines of force through the focus point, and the forces at the contacts.
    for (i, &x) in contacts.iter().enumerate() {
        let colour = FINGER_COLOURS[i % 4];
        if focus_visible {
            let (x0, y0) = map(x);
            let (x1, y1) = map(focus);
            let _ = writeln!(
                svg,
                "<line x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{colour}\" \
                 stroke-width=\"1\" stroke-dasharray=\"5 4\"/>"
            );
        }
        if let Some(&f) = forces.get(i) {
            // Stop short of the focus point so that the line of force shows beyond the arrow.
            let to_focus = dot(sub(focus, x), sub(focus, x)).sqrt();
            let length = if focus_visible {
                reach.min(0.7 * to_focus).max(0.08 * size_of_object)
            } else {
                reach
            };
            let tip = add(x, scale(unit(f), length));
            let (x0, y0) = map(x);
            let (x1, y1) = map(tip);
            let _ = writeln!(
                svg,
                "<line x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{colour}\" \
                 stroke-width=\"2.5\" marker-end=\"url(#arrow)\"/>"
            );
        }
        let (cx, cy) = map(x);
        let _ = writeln!(
            svg,
            "<circle cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"3.5\" fill=\"{colour}\" stroke=\"black\" \
             stroke-width=\"0.8\"/>"
        );
    }
    if focus_visible {
        let (fx, fy) = map(focus);
        let _ = writeln!(
            svg,
            "<circle cx=\"{fx:.1}\" cy=\"{fy:.1}\" r=\"4.5\" fill=\"black\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\">x0</text>",
            fx + 7.0,
            fy - 7.0
        );
    }
    let (gx, gy) = map(centre);
    let _ = writeln!(
        svg,
        "<circle cx=\"{gx:.1}\" cy=\"{gy:.1}\" r=\"4\" fill=\"none\" stroke=\"black\" \
         stroke-width=\"1.5\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\">g</text>",
        gx + 6.0,
        gy + 14.0
    );
    let signs = crate::plan::record::signs_text(&region.signs);
    let _ = writeln!(
        svg,
        "<text x=\"16\" y=\"646\" font-size=\"13\">region {} (quadruple {}): faces {} {} {} {}, \
         signs {}, mu' = {}</text>\n<text x=\"16\" y=\"664\" font-size=\"13\">shortest side {} \
         (object units), centring v = {}, value = {}</text>",
        region.rank,
        region.quadruple,
        region.faces[0],
        region.faces[1],
        region.faces[2],
        region.faces[3],
        signs,
        region.mu_used,
        region.region.u.to_decimal(5),
        region.region.v.to_decimal(4),
        region.region.optimum.to_decimal(5)
    );
    if let Some(tilt) = &region.tilt {
        let [scale, first, second] = tilt_caption(tilt, &region.faces);
        let _ = writeln!(
            svg,
            "<text x=\"16\" y=\"700\" font-size=\"11\" fill=\"#444\">{scale}</text>\n\
             <text x=\"16\" y=\"714\" font-size=\"11\" fill=\"#444\">{first}</text>\n\
             <text x=\"16\" y=\"728\" font-size=\"11\" fill=\"#444\">{second}</text>"
        );
    }
    let note = if focus_visible {
        "dashed: lines of force meeting at the focus point x0; arrows: forces; \
         g: centre of mass; pale: on a hidden face"
    } else {
        "arrows: forces (the focus point lies far outside the picture); g: centre of mass"
    };
    let _ = writeln!(
        svg,
        "<text x=\"16\" y=\"684\" font-size=\"11\" fill=\"#444\">{note}</text>"
    );
    svg.push_str("</svg>\n");
    svg
}

/// The caption lines of a region planned with tilted sub-pyramids: their common scale, and
/// each face's axis (dotted arrows in the picture), two a line (four did not fit the width).
fn tilt_caption(tilt: &crate::plan::record::TiltRecord, faces: &[usize; 4]) -> [String; 3] {
    let axes: Vec<String> = tilt
        .axes
        .iter()
        .zip(faces)
        .map(|(axis, face)| {
            let c: Vec<String> = axis.0.iter().map(|q| q.to_decimal(3)).collect();
            format!("F{face} ({})", c.join(", "))
        })
        .collect();
    let (first, second) = axes.split_at(axes.len().min(2));
    [
        format!(
            "tilted sub-pyramids inside the cones (dotted arrows: their axes), common scale {}",
            tilt.scale.to_decimal(4)
        ),
        format!("axes {},", first.join(", ")),
        second.join(", "),
    ]
}

/// Among 256 directions spread over the sphere (a Fibonacci lattice; display only), the
/// view that shows both the region and the object's shape: the largest smallest `|cos|`
/// between the view and the contact faces' normals (the least visible rectangle seen least
/// obliquely) and the object's axis of smallest extent (its thinnest principal axis: seen
/// across it a plate or an extruded profile such as an L-bracket collapses to a strip).
fn best_view(object: &Object, region: &RankedRegion) -> P3 {
    let normals: Vec<P3> = region
        .faces
        .iter()
        .filter_map(|&f| object.faces.get(f))
        .map(|face| unit(approx(&face.normal)))
        .collect();
    let at = Centred::of(object);
    let vertices: Vec<P3> = object.vertices.iter().map(|v| at.point(v)).collect();
    let thinnest = principal_axes(&vertices).into_iter().next();
    view_showing(&normals, thinnest.as_slice())
}

/// The lattice direction of [`best_view`] for unit `normals` and unit `axes`.
fn view_showing(normals: &[P3], axes: &[P3]) -> P3 {
    let count = 256;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let score = |view: P3| {
        normals
            .iter()
            .chain(axes)
            .map(|n| dot(*n, view).abs())
            .fold(f64::INFINITY, f64::min)
    };
    let mut best = unit([-1.0, -0.6, -0.45]);
    let mut best_score = score(best);
    for k in 0..count {
        let z = 1.0 - 2.0 * (k as f64 + 0.5) / count as f64;
        let r = (1.0 - z * z).sqrt();
        let angle = golden * k as f64;
        let view = [r * angle.cos(), r * angle.sin(), z];
        let s = score(view);
        if s > best_score {
            best = view;
            best_score = s;
        }
    }
    best
}

/// The eigenvectors of the points' covariance (unit, orthogonal; by Jacobi rotations), by
/// increasing eigenvalue: the object's directions of smallest to largest extent.
fn principal_axes(points: &[P3]) -> Vec<P3> {
    if points.is_empty() {
        return Vec::new();
    }
    let n = points.len() as f64;
    let mean = scale(points.iter().fold([0.0; 3], |a, p| add(a, *p)), 1.0 / n);
    let mut c = [[0.0f64; 3]; 3];
    for p in points {
        let d = sub(*p, mean);
        for i in 0..3 {
            for j in 0..3 {
                c[i][j] += d[i] * d[j] / n;
            }
        }
    }
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..32 {
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if c[p][q].abs() < 1e-300 {
                continue;
            }
            let theta = 0.5 * (2.0 * c[p][q]).atan2(c[q][q] - c[p][p]);
            let (sin, cos) = theta.sin_cos();
            // c <- J^T c J with J the rotation in the (p, q) plane; v <- v J.
            let turn = |row: &mut [f64; 3]| {
                let (xp, xq) = (row[p], row[q]);
                row[p] = cos * xp - sin * xq;
                row[q] = sin * xp + cos * xq;
            };
            c.iter_mut().for_each(turn); // c J
            let (rp, rq) = (c[p], c[q]);
            for k in 0..3 {
                // J^T (c J): rows p and q mixed.
                c[p][k] = cos * rp[k] - sin * rq[k];
                c[q][k] = sin * rp[k] + cos * rq[k];
            }
            v.iter_mut().for_each(turn); // v J
        }
    }
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| c[a][a].total_cmp(&c[b][b]));
    order
        .iter()
        .map(|&k| unit([v[0][k], v[1][k], v[2][k]]))
        .collect()
}

fn polygon_points(points: impl Iterator<Item = (f64, f64)>) -> String {
    points
        .map(|(x, y)| format!("{x:.1},{y:.1}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The largest distance between two vertices (approximate, for drawing scales).
fn object_extent(object: &Object) -> f64 {
    let at = Centred::of(object);
    let points: Vec<P3> = object.vertices.iter().map(|v| at.point(v)).collect();
    let mut extent: f64 = 0.0;
    for a in &points {
        for b in &points {
            extent = extent.max(dot(sub(*a, *b), sub(*a, *b)).sqrt());
        }
    }
    extent.max(1e-9)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_parse_and_reject() {
        assert_eq!(parse_view("1,2,4").unwrap(), [0.25, 0.5, 1.0]);
        assert_eq!(parse_view("-2,1/2,0").unwrap(), [-1.0, 0.25, 0.0]);
        assert_eq!(parse_view("1e300,1e-300,0").unwrap(), [1.0, 0.0, 0.0]);
        for (bad, says) in [
            ("0,0,0", "is zero"),
            ("0,0.0,0/5", "is zero"),
            ("1,2", "is not x,y,z"),
            ("1,2,3,4", "is not x,y,z"),
            ("a,b,c", "not a number"),
            ("inf,1,1", "not a number"),
            ("NaN,1,1", "not a number"),
            ("1e100000,0,0", "beyond the limit"),
        ] {
            let e = parse_view(bad).unwrap_err().to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn principal_axes_of_a_long_box_are_its_edges() {
        // A 4 x 2 x 1 box turned by 30 degrees about z: the axes are the turned edges.
        let (sin, cos) = (0.5f64, 0.75f64.sqrt());
        let mut points = Vec::new();
        for x in [-2.0, 2.0] {
            for y in [-1.0, 1.0] {
                for z in [-0.5, 0.5] {
                    points.push([cos * x - sin * y, sin * x + cos * y, z]);
                }
            }
        }
        let axes = principal_axes(&points);
        // Smallest extent first: z (1), then the short edge (2), then the long one (4).
        for (axis, edge) in axes
            .iter()
            .zip([[0.0, 0.0, 1.0], [-sin, cos, 0.0], [cos, sin, 0.0]])
        {
            assert!((dot(*axis, edge).abs() - 1.0).abs() < 1e-9, "{axes:?}");
        }
    }

    #[test]
    fn an_extruded_l_is_not_seen_edge_on() {
        // The L-prism (L in the xy-plane, extruded along z), contacts on four of its side
        // faces (normals in the xy-plane): the view must show the L (along z) and the
        // rectangles (along the normals), so it is oblique to both.
        let object = crate::grasp::faces::load_object(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/corpus/objects/l-prism.off"
        )))
        .unwrap();
        let side: Vec<P3> = object
            .faces
            .iter()
            .map(|f| unit(approx(&f.normal)))
            .filter(|n| n[2].abs() < 1e-9)
            .take(4)
            .collect();
        assert_eq!(side.len(), 4);
        let vertices: Vec<P3> = object.vertices.iter().map(approx).collect();
        let thinnest = principal_axes(&vertices)[0];
        assert!((thinnest[2].abs() - 1.0).abs() < 1e-9, "{thinnest:?}");
        let view = view_showing(&side, &[thinnest]);
        assert!(view[2].abs() > 0.5, "{view:?} sees the L nearly edge-on");
        for n in &side {
            assert!(
                dot(*n, view).abs() > 0.5,
                "{view:?} sees a rectangle edge-on"
            );
        }
        // Without the shape's axes the view is edge-on to the L: what the axes fix.
        let contacts_only = view_showing(&side, &[]);
        assert!(contacts_only[2].abs() < 0.2, "{contacts_only:?}");
    }

    #[test]
    fn camera_axes_are_orthonormal() {
        let c = Camera::new([-1.0, -0.6, -0.45]);
        for (a, b) in [
            (c.right, c.up),
            (c.up, c.towards_viewer),
            (c.right, c.towards_viewer),
        ] {
            assert!(dot(a, b).abs() < 1e-12);
        }
        assert!((dot(c.up, c.up) - 1.0).abs() < 1e-12);
        // A point nearer the eye has larger depth.
        assert!(c.depth([-1.0, -0.6, -0.45]) < c.depth([1.0, 0.6, 0.45]));
    }
}
