//! The checker's own mesh readers against mutated files: corpus meshes (OFF, OBJ, ASCII and
//! binary STL) and PLY files built here (ASCII, binary little- and big-endian) with random
//! bytes changed, inserted or cut, and each read in every format. A reader returns a mesh or
//! an error message, and never panics, nor do the whole-mesh checks after it. The valid files must read as the same solid in their
//! own format (the cube), which is what the mutations start from.

use certify_grasp::check::mesh::parse;
use certify_grasp::proof::types::MeshFormat;
use proptest::prelude::*;
use std::path::PathBuf;

fn corpus(name: &str) -> Vec<u8> {
    std::fs::read(
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("corpus/objects")
            .join(name),
    )
    .unwrap()
}

/// The unit cube as PLY, quads wound counter-clockwise from outside.
fn cube_ply(format: &str) -> Vec<u8> {
    let vertices = [
        [0, 0, 0],
        [1, 0, 0],
        [1, 1, 0],
        [0, 1, 0],
        [0, 0, 1],
        [1, 0, 1],
        [1, 1, 1],
        [0, 1, 1],
    ];
    let faces: [[i32; 4]; 6] = [
        [0, 3, 2, 1],
        [4, 5, 6, 7],
        [0, 1, 5, 4],
        [1, 2, 6, 5],
        [2, 3, 7, 6],
        [3, 0, 4, 7],
    ];
    let mut bytes = format!(
        "ply\nformat {format} 1.0\nelement vertex 8\nproperty float x\nproperty float y\n\
         property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n"
    )
    .into_bytes();
    let big = format == "binary_big_endian";
    for v in vertices {
        for c in v {
            let x = c as f32;
            match format {
                "ascii" => bytes.extend(format!("{c} ").as_bytes()),
                _ => bytes.extend(if big {
                    x.to_be_bytes()
                } else {
                    x.to_le_bytes()
                }),
            }
        }
        if format == "ascii" {
            bytes.pop();
            bytes.push(b'\n');
        }
    }
    for f in faces {
        if format == "ascii" {
            bytes.extend(format!("4 {} {} {} {}\n", f[0], f[1], f[2], f[3]).as_bytes());
        } else {
            bytes.push(4);
            for i in f {
                bytes.extend(if big {
                    i.to_be_bytes()
                } else {
                    i.to_le_bytes()
                });
            }
        }
    }
    bytes
}

/// The valid files and their declared formats.
fn files() -> Vec<(Vec<u8>, MeshFormat)> {
    vec![
        (corpus("cube.off"), MeshFormat::Off),
        (corpus("decimal-box.obj"), MeshFormat::Obj),
        (corpus("cube-ascii.stl"), MeshFormat::Stl),
        (corpus("cube-binary.stl"), MeshFormat::Stl),
        (cube_ply("ascii"), MeshFormat::Ply),
        (cube_ply("binary_little_endian"), MeshFormat::Ply),
        (cube_ply("binary_big_endian"), MeshFormat::Ply),
    ]
}

const FORMATS: [MeshFormat; 4] = [
    MeshFormat::Off,
    MeshFormat::Obj,
    MeshFormat::Stl,
    MeshFormat::Ply,
];

#[test]
fn the_unmutated_files_are_closed_connected_solids() {
    for (bytes, format) in files() {
        let mesh = parse(format, &bytes).unwrap_or_else(|e| panic!("{format}: {e}"));
        mesh.check_polygons().unwrap();
        mesh.embedded().unwrap();
        mesh.closed_and_oriented().unwrap();
        mesh.connected().unwrap();
        assert!(mesh.orientation().is_ok(), "{format}");
    }
}

/// One mutation: overwrite, insert or remove a byte, or cut the file.
#[derive(Clone, Debug)]
enum Mutation {
    Set(usize, u8),
    Insert(usize, u8),
    Remove(usize),
    Cut(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let interesting = prop_oneof![
        any::<u8>(),
        Just(b'\n'),
        Just(b' '),
        Just(b'0'),
        Just(b'9'),
        Just(b'-'),
        Just(b'/'),
        Just(b'#'),
        Just(0xff),
    ];
    prop_oneof![
        (any::<usize>(), interesting.clone()).prop_map(|(at, b)| Mutation::Set(at, b)),
        (any::<usize>(), interesting).prop_map(|(at, b)| Mutation::Insert(at, b)),
        any::<usize>().prop_map(Mutation::Remove),
        any::<usize>().prop_map(Mutation::Cut),
    ]
}

fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    let n = bytes.len().max(1);
    match *m {
        Mutation::Set(at, b) if !bytes.is_empty() => bytes[at % n] = b,
        Mutation::Insert(at, b) => bytes.insert(at % (bytes.len() + 1), b),
        Mutation::Remove(at) if !bytes.is_empty() => {
            bytes.remove(at % n);
        }
        Mutation::Cut(at) => bytes.truncate(at % n),
        _ => {}
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn mutated_meshes_are_read_or_refused_never_a_panic(
        file in 0usize..7,
        mutations in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (mut bytes, _) = files().swap_remove(file);
        for m in &mutations {
            apply(&mut bytes, m);
        }
        for format in FORMATS {
            if let Ok(mesh) = parse(format, &bytes) {
                // The whole-mesh facts must not panic either.
                let proper = mesh.check_polygons().is_ok();
                let _ = mesh.closed_and_oriented();
                let _ = mesh.connected();
                if mesh.orientation().is_ok() {
                    let _ = mesh.centre_of_mass();
                }
                if proper {
                    let _ = mesh.embedded();
                }
            }
        }
    }
}
