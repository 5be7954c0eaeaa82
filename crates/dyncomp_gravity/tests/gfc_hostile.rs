//! Hostile .gfc input (issue 8, D10-D12): the repository's GGM05C and GEM-T1 files, mutated in
//! a temporary folder, are refused with an error naming the file, the line and the field; no
//! mutation panics or aborts. Expected line numbers are found in the unmutated text by the test
//! itself, not taken from the reader.

use std::path::{Path, PathBuf};

use dyncomp_gravity::{GravityError, GravityField, SphericalHarmonics};
use dyncomp_math::data_path;

const GGM05C: &str = "gravity/GGM05C_8x8_truncated.gfc";
const GEMT1: &str = "gravity/GEMT1.gfc";

fn source(rel: &str) -> String {
    let p = data_path(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| {
        panic!(
            "reference field {}: {e} (the repository's python/dyncomp/data folder holds it)",
            p.display()
        )
    })
}

/// Write `bytes` as `name` in a temporary folder of the test (`tag`), read it with the file
/// reader, then remove the file and the folder again.
fn load_bytes(
    tag: &str,
    name: &str,
    bytes: &[u8],
) -> (PathBuf, Result<GravityField, GravityError>) {
    let dir =
        std::env::temp_dir().join(format!("dyncomp-gfc-hostile-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    let r = GravityField::from_gfc_file(&path);
    std::fs::remove_file(&path).unwrap();
    let _ = std::fs::remove_dir(&dir);
    (path, r)
}

fn load(tag: &str, name: &str, text: &str) -> (PathBuf, Result<GravityField, GravityError>) {
    load_bytes(tag, name, text.as_bytes())
}

/// 1-based number of the first line at or after `begin_of_head` whose whitespace-separated
/// tokens start with `prefix` (the free text above the header may start with the same words).
fn line_of(text: &str, prefix: &[&str]) -> usize {
    let head = text
        .lines()
        .position(|l| l.starts_with("begin_of_head"))
        .unwrap_or(0);
    text.lines()
        .enumerate()
        .skip(head)
        .find(|(_, l)| {
            l.split_whitespace()
                .take(prefix.len())
                .eq(prefix.iter().copied())
        })
        .unwrap_or_else(|| panic!("no line starting with {prefix:?}"))
        .0
        + 1
}

/// Replace the line starting with `prefix` by `new` (None: delete it).
fn edit(text: &str, prefix: &[&str], new: Option<&str>) -> String {
    let k = line_of(text, prefix) - 1;
    let mut out: Vec<&str> = text.lines().collect();
    match new {
        Some(l) => out[k] = l,
        None => {
            out.remove(k);
        }
    }
    out.join("\n") + "\n"
}

/// The error's message, checked to start with `path:line:` and to contain every `needle`.
fn expect_err(
    r: Result<impl std::fmt::Debug, GravityError>,
    path: &Path,
    line: usize,
    needles: &[&str],
) {
    let e = r.expect_err("hostile input was accepted").to_string();
    println!("{e}");
    let head = format!("{}:{line}:", path.display());
    assert!(
        e.starts_with(&head),
        "expected `{head}` at the start of: {e}"
    );
    for n in needles {
        assert!(e.contains(n), "expected `{n}` in: {e}");
    }
}

#[test]
fn d10_deleted_c20_is_refused_at_the_degree_used() {
    let src = source(GGM05C);
    let l20 = line_of(&src, &["gfc", "2", "0"]);
    let text = edit(&src, &["gfc", "2", "0"], None);
    let (path, r) = load("d10a", "GGM05C.gfc", &text);
    let f = r.expect("the header and the data agree; completeness is checked at use");
    // a point mass does not use C20; 8x8 does: the gap is refused, not taken as zero
    assert!(SphericalHarmonics::new(&f, 0, 0).is_ok());
    assert!(SphericalHarmonics::new(&f, 1, 1).is_ok());
    expect_err(
        SphericalHarmonics::new(&f, 8, 8),
        &path,
        l20,
        &[
            "(2, 0) is missing",
            "degree 8 order 8",
            &format!("after line {}", l20 - 1),
        ],
    );
}

#[test]
fn d10_missing_88_matters_only_when_order_8_is_used() {
    let src = source(GGM05C);
    let l88 = line_of(&src, &["gfc", "8", "8"]);
    let text = edit(&src, &["gfc", "8", "8"], None);
    let (path, r) = load("d10b", "GGM05C.gfc", &text);
    let f = r.unwrap();
    assert!(SphericalHarmonics::new(&f, 8, 7).is_ok());
    expect_err(
        SphericalHarmonics::new(&f, 8, 8),
        &path,
        l88,
        &["(8, 8) is missing"],
    );
}

#[test]
fn d10_file_cut_before_53_is_refused() {
    let src = source(GGM05C);
    let l53 = line_of(&src, &["gfc", "5", "3"]);
    let cut: String = src
        .lines()
        .take(l53 - 1)
        .map(|l| format!("{l}\n"))
        .collect();
    let lmax = line_of(&src, &["max_degree"]);
    let (path, r) = load("d10c", "GGM05C.gfc", &cut);
    expect_err(
        r,
        &path,
        lmax,
        &["max_degree 8 disagrees", "highest degree is 5", "(5, 3)"],
    );
    // with the header edited to agree (max_degree 5) the gap is named at 5x5, not at 5x2
    let cut5 = edit(&cut, &["max_degree"], Some("max_degree 5"));
    let (path, r) = load("d10c", "GGM05C_5.gfc", &cut5);
    let f = r.unwrap();
    assert!(SphericalHarmonics::new(&f, 5, 2).is_ok());
    expect_err(
        SphericalHarmonics::new(&f, 5, 5),
        &path,
        l53,
        &["(5, 3) is missing"],
    );
}

#[test]
fn d10_gemt1_gap_and_unnormalised_label() {
    let src = source(GEMT1);
    let l = line_of(&src, &["gfc", "20", "13"]);
    let (path, r) = load("d10d", "GEMT1.gfc", &edit(&src, &["gfc", "20", "13"], None));
    let f = r.unwrap();
    assert!(SphericalHarmonics::new(&f, 19, 19).is_ok());
    assert!(SphericalHarmonics::new(&f, 36, 12).is_ok());
    expect_err(
        SphericalHarmonics::new(&f, 36, 36),
        &path,
        l,
        &["(20, 13) is missing"],
    );
    // fully normalised numbers labelled `unnormalized`: converting them gives |Cbar| >> 1
    let lied = edit(&src, &["norm"], Some("norm unnormalized"));
    let (path, r) = load("d10d", "GEMT1_unnorm.gfc", &lied);
    let e = r.as_ref().map(|_| ()).unwrap_err().to_string();
    assert!(
        e.contains("unnormalised") && e.contains("implausible"),
        "{e}"
    );
    assert!(e.starts_with(&format!("{}:", path.display())), "{e}");
    println!("{e}");
}

#[test]
fn d10_duplicate_names_both_lines() {
    let src = source(GGM05C);
    let l31 = line_of(&src, &["gfc", "3", "1"]);
    let dup = src.lines().nth(l31 - 1).unwrap().to_string();
    let text = format!("{src}{dup}\n");
    let last = text.lines().count();
    let (path, r) = load("dup", "GGM05C.gfc", &text);
    expect_err(
        r,
        &path,
        last,
        &["duplicate coefficient (3, 1)", &format!("line {l31}")],
    );
}

#[test]
fn d10_non_finite_and_implausible_values_are_refused() {
    let src = source(GGM05C);
    let l42 = line_of(&src, &["gfc", "4", "2"]);
    let cases: [(&str, &[&str]); 7] = [
        ("gfc 4 2 nan 6.6e-07", &["C value `nan`", "(4, 2)"]),
        ("gfc 4 2 3.5e-07 -inf", &["S value `-inf`", "(4, 2)"]),
        ("gfc 4 2 3.5e-07 1e999", &["S value `1e999`"]),
        ("gfc 4 2 1.5 6.6e-07", &["(4, 2): C = 1.5e0 is implausible"]),
        (
            "gfc 4 2 3.5e-07 -2D+00",
            &["(4, 2): S = -2e0 is implausible"],
        ),
        ("gfc 4 2 3.5e-07", &["needs n m C S"]),
        ("gfc 4 x 3.5e-07 6.6e-07", &["order `x`"]),
    ];
    for (i, (line, needles)) in cases.iter().enumerate() {
        let (path, r) = load(
            "vals",
            &format!("v{i}.gfc"),
            &edit(&src, &["gfc", "4", "2"], Some(line)),
        );
        expect_err(r, &path, l42, needles);
    }
    let l40 = line_of(&src, &["gfc", "4", "0"]);
    let (path, r) = load(
        "vals",
        "s40.gfc",
        &edit(&src, &["gfc", "4", "0"], Some("gfc 4 0 5.4e-07 1e-9")),
    );
    expect_err(r, &path, l40, &["(4, 0): S value `1e-9` must be 0"]);
    let (path, r) = load(
        "vals",
        "m_gt_n.gfc",
        &edit(&src, &["gfc", "4", "0"], Some("gfc 4 5 0 0")),
    );
    expect_err(r, &path, l40, &["(n, m) = (4, 5)"]);
    let l00 = line_of(&src, &["gfc", "0", "0"]);
    let (path, r) = load(
        "vals",
        "c00.gfc",
        &edit(&src, &["gfc", "0", "0"], Some("gfc 0 0 2.0 0.0")),
    );
    expect_err(r, &path, l00, &["(0, 0): C = 2e0 must be 1"]);
}

#[test]
fn d12_coefficient_1e308_is_refused_at_load() {
    let src = source(GGM05C);
    for (key, new) in [
        (["gfc", "5", "5"], "gfc 5 5 1e308 0.0"),
        (["gfc", "8", "3"], "gfc 8 3 -1.0e+308 1.0e+308"),
        (["gfc", "0", "0"], "gfc 0 0 1e308 0.0"),
    ] {
        let l = line_of(&src, &key);
        let (path, r) = load("d12", "GGM05C.gfc", &edit(&src, &key, Some(new)));
        expect_err(r, &path, l, &[&format!("({}, {})", key[1], key[2])]);
    }
}

#[test]
fn header_missing_repeated_or_disagreeing_is_refused() {
    let src = source(GGM05C);
    let lend = line_of(&src, &["end_of_head"]);
    for key in ["max_degree", "norm", "earth_gravity_constant", "radius"] {
        let (path, r) = load("head", &format!("no_{key}.gfc"), &edit(&src, &[key], None));
        // the header lost a line: end_of_head moved up by one
        expect_err(r, &path, lend - 1, &["lacks", key]);
    }
    let lmax = line_of(&src, &["max_degree"]);
    let (path, r) = load(
        "head",
        "max9.gfc",
        &edit(&src, &["max_degree"], Some("max_degree 9")),
    );
    expect_err(
        r,
        &path,
        lmax,
        &["max_degree 9 disagrees", "highest degree is 8", "(9, 0)"],
    );
    let l80 = line_of(&src, &["gfc", "8", "0"]);
    let (path, r) = load(
        "head",
        "max7.gfc",
        &edit(&src, &["max_degree"], Some("max_degree 7")),
    );
    expect_err(r, &path, l80, &["(8, 0) outside", "max_degree = 7"]);
    let lgm = line_of(&src, &["earth_gravity_constant"]);
    let km = edit(
        &src,
        &["earth_gravity_constant"],
        Some("earth_gravity_constant 398600.4415"),
    );
    let (path, r) = load("head", "gm_km.gfc", &km);
    expect_err(
        r,
        &path,
        lgm,
        &["`earth_gravity_constant`", "surface gravity", "units"],
    );
    let rkm = edit(&src, &["radius"], Some("radius 6378.1363"));
    let (path, r) = load("head", "r_km.gfc", &rkm);
    expect_err(r, &path, lgm, &["`radius` 6378.1363", "surface gravity"]);
    let (path, r) = load(
        "head",
        "gm_neg.gfc",
        &edit(
            &src,
            &["earth_gravity_constant"],
            Some("earth_gravity_constant -3.986e14"),
        ),
    );
    expect_err(
        r,
        &path,
        lgm,
        &["`earth_gravity_constant` must be a positive number"],
    );
    let lnorm = line_of(&src, &["norm"]);
    let (path, r) = load("head", "norm.gfc", &edit(&src, &["norm"], Some("norm 4pi")));
    expect_err(r, &path, lnorm, &["`norm`", "4pi"]);
    // a repeated keyword: the reader and the catalogue's header check could pick different ones
    let lr = line_of(&src, &["radius"]);
    let twice = edit(
        &src,
        &["radius"],
        Some("radius 6378136.3\nradius 6378137.0"),
    );
    let (path, r) = load("head", "r_twice.gfc", &twice);
    expect_err(
        r,
        &path,
        lr + 1,
        &["`radius` repeated", &format!("line {lr}")],
    );
    let (path, r) = load("head", "nohead.gfc", "gfc 0 0 1 0\n");
    expect_err(r, &path, 1, &["end_of_head"]);
    let head_only: String = src.lines().take(lend).map(|l| format!("{l}\n")).collect();
    let (path, r) = load("head", "nodata.gfc", &head_only);
    expect_err(r, &path, lend, &["no `gfc` coefficient line"]);
}

#[test]
fn d11_huge_max_degree_does_not_allocate() {
    let src = source(GGM05C);
    let lmax = line_of(&src, &["max_degree"]);
    for big in ["1000000000", "100000", "18446744073709551615"] {
        let t0 = std::time::Instant::now();
        let text = edit(&src, &["max_degree"], Some(&format!("max_degree {big}")));
        let (path, r) = load("d11", "big.gfc", &text);
        expect_err(r, &path, lmax, &[&format!("max_degree {big} disagrees")]);
        // data that reaches the claimed degree with a single line: too sparse to allocate
        let text = format!("{text}gfc {big} 0 1e-9 0\n");
        let (path, r) = load("d11", "big_line.gfc", &text);
        expect_err(
            r,
            &path,
            lmax,
            &["too incomplete", "the first missing coefficient is (9, 0)"],
        );
        println!(
            "max_degree {big}: refused in {:.1} ms",
            t0.elapsed().as_secs_f64() * 1e3
        );
    }
}

/// splitmix64 (Steele, Lea & Flood 2014): a small deterministic generator for the mutations.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// One random mutation of `src`: byte flip/insert/delete, truncation, line delete/duplicate/
/// swap, or a numeric token replaced by an edge value.
fn mutate(src: &[u8], rng: &mut Rng) -> Vec<u8> {
    const BYTES: &[u8] = b"0123456789.-+eEdD \t\nxn";
    const EDGES: &[&str] = &[
        "1e308",
        "-1e308",
        "1e-320",
        "nan",
        "inf",
        "-0",
        "0",
        "1",
        "2",
        "9",
        "36",
        "1000000000",
        "18446744073709551616",
        "-1",
        "1.0000001",
        "",
        "1e",
        "0x10",
    ];
    let mut b = src.to_vec();
    let lines =
        |b: &[u8]| -> Vec<Vec<u8>> { b.split(|&c| c == b'\n').map(<[u8]>::to_vec).collect() };
    match rng.below(8) {
        0 => {
            let k = rng.below(b.len());
            b[k] = if rng.below(2) == 0 {
                BYTES[rng.below(BYTES.len())]
            } else {
                rng.next() as u8
            };
        }
        1 => {
            let k = rng.below(b.len());
            b.insert(k, BYTES[rng.below(BYTES.len())]);
        }
        2 => {
            b.remove(rng.below(b.len()));
        }
        3 => b.truncate(rng.below(b.len())),
        4 | 5 => {
            let mut ls = lines(&b);
            let k = rng.below(ls.len());
            match rng.below(3) {
                0 => {
                    ls.remove(k);
                }
                1 => {
                    let l = ls[k].clone();
                    ls.insert(rng.below(ls.len()), l);
                }
                _ => {
                    let j = rng.below(ls.len());
                    ls.swap(k, j);
                }
            }
            b = ls.join(&b'\n');
        }
        _ => {
            // replace one whitespace-separated token of a random line by an edge value
            let mut ls = lines(&b);
            let k = rng.below(ls.len());
            let text = String::from_utf8_lossy(&ls[k]).into_owned();
            let mut toks: Vec<String> = text.split_whitespace().map(str::to_string).collect();
            if !toks.is_empty() {
                let j = rng.below(toks.len());
                toks[j] = EDGES[rng.below(EDGES.len())].to_string();
                ls[k] = toks.join(" ").into_bytes();
            }
            b = ls.join(&b'\n');
        }
    }
    b
}

#[test]
fn property_random_mutations_never_panic() {
    let src = source(GGM05C).into_bytes();
    let mut rng = Rng(0x6766_6320_686f_7374); // fixed seed: the run is reproducible
    let n_cases = 6000;
    let (mut accepted, mut usable, mut not_utf8) = (0usize, 0usize, 0usize);
    let mut kinds = std::collections::BTreeMap::<&str, usize>::new();
    for case in 0..n_cases {
        let mut b = mutate(&src, &mut rng);
        if rng.below(4) == 0 {
            b = mutate(&b, &mut rng); // some inputs carry two mutations
        }
        let Ok(text) = std::str::from_utf8(&b) else {
            not_utf8 += 1; // read_to_string refuses these with an Io error (checked below)
            continue;
        };
        let outcome = std::panic::catch_unwind(|| {
            let f = GravityField::from_gfc_str(text, "mutated.gfc")?;
            let (d, o) = (f.max_degree.min(8), f.max_degree.min(8));
            let sh = SphericalHarmonics::new(&f, d, o)?;
            let (a, g) = sh.accel_and_gradient_ecef([4.0e6, -3.0e6, 4.5e6]);
            Ok::<_, GravityError>(a.iter().chain(g.iter().flatten()).all(|x| x.is_finite()))
        });
        match outcome {
            Err(_) => panic!("case {case}: the reader panicked on:\n{text}"),
            Ok(Ok(finite)) => {
                accepted += 1;
                usable += 1;
                assert!(
                    finite,
                    "case {case}: an accepted field gave a non-finite acceleration:\n{text}"
                );
            }
            Ok(Err(e)) => {
                let kind = match e {
                    GravityError::Io { .. } => "io",
                    GravityError::Parse { .. } => "parse",
                    GravityError::Header { .. } => "header",
                    GravityError::Missing { .. } => "missing",
                    GravityError::Degree { .. } => "degree",
                };
                if kind == "missing" {
                    accepted += 1; // loaded; refused at use
                }
                *kinds.entry(kind).or_default() += 1;
                assert!(
                    e.to_string().starts_with("mutated.gfc:"),
                    "case {case}: {e}"
                );
            }
        }
    }
    println!(
        "{n_cases} mutated GGM05C files: loaded {accepted} (usable at 8x8 {usable}), typed errors \
         {kinds:?}, not UTF-8 {not_utf8}, panics 0"
    );
    assert!(
        kinds.values().sum::<usize>() > n_cases / 4,
        "the mutations should mostly be refused"
    );
    let mut bad = src.clone();
    bad[100] = 0xff;
    let (_, r) = load_bytes("prop", "not_utf8.gfc", &bad);
    let e = r.unwrap_err();
    println!("{e}");
    assert!(matches!(e, GravityError::Io { .. }), "{e}");
}
