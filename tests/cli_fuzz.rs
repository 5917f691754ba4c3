//! The `railwear` binary with random and malformed arguments and case files: `run` with values
//! it must refuse at parse time (never a real run), `geometry` with tiny sweeps over random
//! options and malformed profile files, `contact` with mutated and truncated JSON, and random
//! subcommands. Each invocation must end within [`LIMIT`] (else it is killed: failure), never
//! panic (no "panicked at", no backtrace with RUST_BACKTRACE=1), and when it fails exit with 2
//! and exactly one `error: ` line on stderr (other stderr lines only `warning: ` or the
//! `--repair` report); `run` with a refused value must fail.
//!
//! Deterministic: a seeded xorshift64*, invocation i draws from seed + i. The count is
//! RAILWEAR_CLI_FUZZ_COUNT (default 2000, about 6 s on 2 cores; 20 000 took 59 s), the seed
//! RAILWEAR_CLI_FUZZ_SEED (default 1). To run more by hand, e.g. 20 000 invocations:
//!
//!     RAILWEAR_CLI_FUZZ_COUNT=20000 RAILWEAR_CLI_FUZZ_SEED=7 \
//!         nice cargo test --release --test cli_fuzz -- --nocapture
//!
//! A failure prints the seed, the arguments and the case file; rerun it alone with
//! RAILWEAR_CLI_FUZZ_SEED=<seed + i> RAILWEAR_CLI_FUZZ_COUNT=1.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Wall-clock limit of one invocation.
const LIMIT: Duration = Duration::from_secs(10);

/// xorshift64* (Vigna): enough for picking test inputs.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// 0..n (0 for n = 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
}

/// Number-like values, good and bad, for any option.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "5",
    "-5",
    "10",
    "40",
    "0.5",
    "1e-300",
    "1e300",
    "-1e300",
    "NaN",
    "inf",
    "-inf",
    "abc",
    "",
    " ",
    "1,2",
    "0x10",
    "1e",
    "--",
    "-",
    "9999999999999999999999",
    "2.5",
    "100",
    "1435",
    "1360",
    "14",
    "0.1",
    "360",
    "360.01",
    "0.35",
    "1,2,3",
    ",",
    "1,,2",
];

/// For `run`: one option with a value it must refuse, at parse time.
const RUN_REFUSED: &[(&str, &[&str])] = &[
    ("--speed", &["0", "-5", "0.35", "360.5", "NaN", "inf", "fast", "1e9", ""]),
    ("--superelevation", &["-1", "201", "NaN", "x"]),
    ("--cant", &["-5", "5", "9.99", "-40", "NaN", "inf", "1:40"]),
    ("--radius", &["0", "-800", "49.9", "1e6", "NaN"]),
    ("--passes", &["0", "-1", "2.5", "1000001", "1e3", "x"]),
    ("--scale", &["0", "-1", "1e10", "NaN"]),
    ("--wear-coefficient", &["-1e-6", "1", "NaN"]),
    ("--modes", &["0", "2001", "-3", "1.5"]),
    ("--spacing", &["0", "1", "-0.1", "NaN"]),
    ("--analysis-spacing", &["0", "0.6", "NaN"]),
    ("--field-wheel", &["0", "5", "-1", "one"]),
    ("--friction", &["0", "1.01", "-0.3", "NaN"]),
    ("--gauge-depth", &["-1", "51", "NaN"]),
    ("--back-to-back", &["-1", "1601", "NaN"]),
    ("--window", &["-1", "1e6", "NaN"]),
    ("--wheel", &["FOO", "/nonexistent/w.prw", ""]),
    ("--rail", &["BAR", "/nonexistent/r.prr"]),
    ("--set", &["solver.speed", "=1", "no.such.name=1", "solver.speed=x", "solver.speed=0"]),
    ("--frobnicate", &["1"]),
];

/// For `run`: options with accepted values, mixed in around the refused one.
const RUN_GOOD: &[(&str, &[&str])] = &[
    ("--speed", &["80", "120", "0.36"]),
    ("--superelevation", &["0", "150"]),
    ("--cant", &["0", "20", "40"]),
    ("--radius", &["800", "300"]),
    ("--passes", &["1", "3"]),
    ("--friction", &["0.3", "0.01"]),
    ("--wheel", &["S1002", "LM", "lma"]),
    ("--rail", &["60E1", "CHN60"]),
    ("--short", &[]),
    ("--rigid", &[]),
    ("--json", &[]),
    ("--transient", &[]),
];

const GEOMETRY_OPTIONS: &[&str] = &[
    "--wheel",
    "--rail",
    "--rail-left",
    "--rail-right",
    "--wheel-shift",
    "--gauge",
    "--gauge-depth",
    "--cant",
    "--back-to-back",
    "--datum",
    "--radius",
    "--yaw",
    "--amplitudes",
    "--repair",
    "--rail-mirror",
    "--y-min",
    "--y-max",
    "--bogus",
];

/// A contact case that solves quickly (21 x 21 grid), shared with the contact command's tests.
const CASE: &str = include_str!("fixtures/contact_case.json");

/// JSON values put in place of a case's number (none makes a valid but slow case: grids and
/// step counts stay small or out of range).
const JSON_VALUES: &[&str] = &[
    "null",
    "true",
    "\"x\"",
    "[]",
    "{}",
    "[1, 2]",
    "{\"a\": 1}",
    "-1",
    "0",
    "1e308",
    "-1e308",
    "1.5",
    "3",
    "2e9",
    "1e-300",
    "\"steady\"",
    "\"transient\"",
    "70000.0",
    "1e9",
    "-0.0",
    "18446744073709551616",
    "\"\"",
];

/// Malformed (and a few fine) profile files for `geometry`.
fn profile_files(dir: &Path) -> Vec<String> {
    let files: &[(&str, &[u8])] = &[
        ("empty.txt", b""),
        ("one.txt", b"0 0\n"),
        ("two.txt", b"0 0\n1 1\n"),
        ("nan.txt", b"0 0\nNaN 1\n2 2\n3 3\n"),
        ("huge.txt", b"-1e300 0\n0 1e300\n1e300 0\n"),
        ("words.txt", b"this is not\na profile\n"),
        ("binary.dat", &[0, 159, 146, 150, 255, 0, 10, 13]),
        ("folded.txt", b"0 0\n5 1\n3 2\n8 3\n10 4\n"),
        ("dups.txt", b"0 0\n0 0\n1 0.1\n1 0.1\n2 0.4\n"),
        ("garbage.prw", b"header\n{\n  y = [1 2\n"),
        ("garbage.prr", b"$SPCK\n1 2 3\n"),
        ("garbage.ban", b"\x00\x01\x02garbage"),
        ("garbage.whl", b"1;2;3\n"),
        ("line.txt", b"-30 0\n-10 0\n10 0\n30 0\n"),
    ];
    let mut out = vec![];
    for (name, bytes) in files {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        out.push(p.display().to_string());
    }
    out.push(dir.display().to_string()); // a directory
    out
}

/// Mutate the contact case: replace a number, drop or duplicate a field, truncate, flip bytes.
fn mutate_case(r: &mut Rng) -> Vec<u8> {
    let mut text = CASE.to_string();
    let rounds = 1 + r.below(3);
    for _ in 0..rounds {
        match r.below(7) {
            0 | 1 => {
                // Replace one number with another JSON value.
                let spans: Vec<(usize, usize)> = number_spans(&text);
                if let Some(&(a, b)) = spans.get(r.below(spans.len())) {
                    text.replace_range(a..b, r.pick(JSON_VALUES));
                }
            }
            2 => {
                // Drop a "key": value pair up to the next comma.
                let keys: Vec<usize> = text.match_indices("\": ").map(|(i, _)| i).collect();
                if let Some(&k) = keys.get(r.below(keys.len())) {
                    let start = text[..k].rfind('"').unwrap_or(0);
                    if let Some(end) = text[k..].find(',') {
                        text.replace_range(start..k + end + 1, "");
                    }
                }
            }
            3 => {
                let n = text.len();
                text.truncate(r.below(n));
            }
            4 => {
                // Flip one byte to a JSON metacharacter (keep UTF-8: ASCII only in CASE).
                let c = r.pick(&["{", "}", "[", "]", ",", ":", "\"", "\\", "0", "-", " ", "e"]);
                if !text.is_empty() {
                    let i = r.below(text.len());
                    text.replace_range(i..i + 1, c);
                }
            }
            5 => text = format!("[{text}, {text}]"),
            _ => {
                let field = r.pick(&[
                    r#""wear": {"coefficient": -1, "density": 7800}"#,
                    r#""wear": "x""#,
                    r#""grid": {"nx": 0, "ny": 21}"#,
                    r#""unknown": 1"#,
                    r#""rolling": {"speed": 30.0, "mode": "transient"}"#,
                    r#""rolling": {"speed": 30.0, "mode": "transient", "steps": 0, "step_length": 1e-3}"#,
                    r#""geometry": {}"#,
                    r#""geometry": {"gap": {"dx": 1e-3, "dy": 1e-3, "nx": 5, "ny": 5, "h": [0]}}"#,
                ]);
                if let Some(i) = text.rfind('}') {
                    text.insert_str(i, &format!(", {field}"));
                }
            }
        }
    }
    if r.chance(3) {
        return vec![0xff, 0xfe, b'{', 0x80];
    }
    text.into_bytes()
}

/// Byte spans of the numbers in a JSON text (outside strings is enough for CASE).
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = vec![];
    let mut i = 0;
    while i < b.len() {
        let starts =
            b[i].is_ascii_digit() || (b[i] == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        if starts && (i == 0 || !b[i - 1].is_ascii_alphanumeric()) {
            let s = i;
            while i < b.len() && (b[i].is_ascii_digit() || b"+-.eE".contains(&b[i])) {
                i += 1;
            }
            spans.push((s, i));
        } else {
            i += 1;
        }
    }
    spans
}

/// What an invocation must do.
#[derive(Clone, Copy, PartialEq)]
enum Expect {
    /// Fail (exit 2, one error line).
    Refusal,
    /// Either succeed or fail cleanly.
    Either,
}

struct Case {
    args: Vec<String>,
    expect: Expect,
    file: Option<Vec<u8>>,
}

fn push_opt(args: &mut Vec<String>, opt: &str, vals: &[&str], r: &mut Rng) {
    args.push(opt.to_string());
    if !vals.is_empty() {
        args.push(r.pick(vals).to_string());
    }
}

fn generate(r: &mut Rng, profiles: &[String], case_path: &Path) -> Case {
    let s = |v: &str| v.to_string();
    match r.below(10) {
        // run: a refused option among accepted ones, in any order.
        0..=2 => {
            let mut args = vec![s("run")];
            let n = r.below(4);
            let bad_at = r.below(n + 1);
            for k in 0..=n {
                if k == bad_at {
                    let (opt, vals) = RUN_REFUSED[r.below(RUN_REFUSED.len())];
                    push_opt(&mut args, opt, vals, r);
                } else {
                    let (opt, vals) = RUN_GOOD[r.below(RUN_GOOD.len())];
                    push_opt(&mut args, opt, vals, r);
                }
            }
            if r.chance(10) {
                // The last option without its value, or its flag dropped: the refused option
                // stays (or loses its value), so this is refused too.
                args.pop();
            }
            Case { args, expect: Expect::Refusal, file: None }
        }
        // geometry: random options, then a tiny sweep (later options win).
        3..=6 => {
            let mut args = vec![s("geometry")];
            for _ in 0..r.below(5) {
                let opt = r.pick(GEOMETRY_OPTIONS);
                args.push(s(opt));
                if matches!(opt, "--repair" | "--rail-mirror") {
                    continue;
                }
                let v = match opt {
                    "--wheel" | "--rail" | "--rail-left" | "--rail-right" => {
                        if r.chance(50) {
                            profiles[r.below(profiles.len())].clone()
                        } else {
                            s(r.pick(&["S1002", "LM", "LMA", "60E1", "UIC60", "CHN60", "FOO", ""]))
                        }
                    }
                    _ => s(r.pick(NUMBERS)),
                };
                if !r.chance(5) {
                    args.push(v);
                }
            }
            let y0 = r.pick(&["-10", "-3", "0", "-50", "40", "-60"]);
            let y1 = r.pick(&["-5", "0", "3", "10", "50", "60"]);
            let step = r.pick(&["1", "2.5", "5", "10", "0", "-1", "11"]);
            args.extend([s("--y-min"), s(y0), s("--y-max"), s(y1), s("--y-step"), s(step)]);
            Case { args, expect: Expect::Either, file: None }
        }
        // contact with a mutated case file (sometimes extra arguments).
        7 | 8 => {
            let mut args = vec![s("contact")];
            if r.chance(20) {
                args.push(s("--fields"));
            }
            args.push(case_path.display().to_string());
            if r.chance(5) {
                args.push(s(r.pick(&["extra", "--bogus", "-"])));
            }
            Case { args, expect: Expect::Either, file: Some(mutate_case(r)) }
        }
        // anything: random subcommands and tokens.
        _ => {
            let mut args = vec![];
            for _ in 0..r.below(4) {
                args.push(s(r.pick(&[
                    "runn",
                    "geometry",
                    "contact",
                    "run",
                    "--bogus",
                    "-x",
                    "",
                    "\u{e9}",
                    "help2",
                    "--speed",
                    "-5",
                    "/nonexistent.json",
                    "--y-step",
                    "0",
                ])));
            }
            // Keep it cheap: `run` only with a refused value, `contact` never from stdin.
            if args.first().is_some_and(|a| a == "run") {
                args.extend([s("--speed"), s("0")]);
            }
            if args.first().is_some_and(|a| a == "contact") && args.len() == 1 {
                args.push(s("/nonexistent.json"));
            }
            // No arguments: the usage; `geometry` alone: the default sweep.
            let either = args.is_empty() || args[0] == "geometry";
            let expect = if either { Expect::Either } else { Expect::Refusal };
            Case { args, expect, file: None }
        }
    }
}

/// Run one invocation; Err describes the failure.
fn check(bin: &str, case: &Case, case_path: &Path) -> Result<(), String> {
    if let Some(bytes) = &case.file {
        std::fs::write(case_path, bytes).unwrap();
    }
    let mut child = Command::new(bin)
        .args(&case.args)
        .env("RUST_BACKTRACE", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("spawn: {e}"))?;
    // Drain the pipes on threads so a large output cannot block the child.
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut v = vec![];
        std::io::Read::read_to_end(&mut out, &mut v).ok();
        v
    });
    let t_err = std::thread::spawn(move || {
        let mut v = vec![];
        std::io::Read::read_to_end(&mut err, &mut v).ok();
        v
    });
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().map_err(|e| format!("wait: {e}"))? {
            break st;
        }
        if start.elapsed() > LIMIT {
            child.kill().ok();
            child.wait().ok();
            return Err(format!("did not end within {} s (killed)", LIMIT.as_secs()));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let _stdout = t_out.join().unwrap();
    let stderr = String::from_utf8_lossy(&t_err.join().unwrap()).into_owned();
    if stderr.contains("panicked at")
        || stderr.contains("RUST_BACKTRACE")
        || stderr.contains("stack backtrace")
    {
        return Err(format!("panicked: {stderr}"));
    }
    let Some(code) = status.code() else {
        return Err(format!("killed by a signal: {status:?}; stderr {stderr}"));
    };
    if code == 0 {
        return if case.expect == Expect::Refusal {
            Err(format!("accepted, should be refused; stderr {stderr}"))
        } else {
            Ok(())
        };
    }
    if code != 2 {
        return Err(format!("exit code {code}, expected 2; stderr {stderr}"));
    }
    let errors: Vec<&str> = stderr.lines().filter(|l| l.starts_with("error: ")).collect();
    let others: Vec<&str> = stderr
        .lines()
        .filter(|l| {
            !l.starts_with("error: ") && !l.starts_with("warning: ") && !l.contains("dropped")
        })
        .collect();
    if errors.len() != 1 || !others.is_empty() {
        return Err(format!("stderr is not one 'error: ' line: {stderr:?}"));
    }
    if errors[0].trim_end().len() <= "error: ".len() {
        return Err("empty error message".to_string());
    }
    Ok(())
}

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.trim().parse().ok()).unwrap_or(default)
}

#[test]
fn cli_never_hangs_panics_or_rambles() {
    let bin = env!("CARGO_BIN_EXE_railwear");
    let count = env_u64("RAILWEAR_CLI_FUZZ_COUNT", 2000);
    let seed = env_u64("RAILWEAR_CLI_FUZZ_SEED", 1);
    let dir: PathBuf =
        std::env::temp_dir().join(format!("railwear_cli_fuzz_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let profiles = profile_files(&dir);
    let case_path = dir.join("case.json");
    let start = Instant::now();
    let mut failures = vec![];
    let (mut refused, mut ok) = (0usize, 0usize);
    for i in 0..count {
        let mut r = Rng::new(seed + i);
        let case = generate(&mut r, &profiles, &case_path);
        match check(bin, &case, &case_path) {
            Ok(()) => {
                ok += 1;
                if case.expect == Expect::Refusal {
                    refused += 1;
                }
            }
            Err(e) => {
                let file = case.file.as_ref().map(|b| String::from_utf8_lossy(b).into_owned());
                failures.push(format!(
                    "seed {}: args {:?}: {e}; case file {file:?}",
                    seed + i,
                    case.args
                ));
                if failures.len() >= 10 {
                    break;
                }
            }
        }
    }
    // Fixed cases: bad values and the start of their messages.
    let fixed: &[(&[&str], &str)] = &[
        (&["run", "--speed", "0"], "error: run: --speed 0 km/h is outside 0.36 to 360 km/h"),
        (&["run", "--speed", "-5"], "error: run: --speed -5 km/h is outside 0.36 to 360 km/h"),
        (
            &["run", "--fields", "/nonexistent/dir/f.csv"],
            "error: run: --fields /nonexistent/dir/f.csv",
        ),
        (&["geometry", "--cant", "-5"], "error: --cant -5"),
        (
            &["geometry", "--wheel", "FOO"],
            "error: --wheel FOO: not a built-in wheel profile (S1002",
        ),
        (
            &[
                "geometry",
                "--y-min",
                "40",
                "--y-max",
                "50",
                "--y-step",
                "5",
                "--wheel-shift",
                "80,0",
            ],
            "error: geometry: every row of the sweep failed",
        ),
    ];
    for (args, want) in fixed {
        let case = Case {
            args: args.iter().map(|s| s.to_string()).collect(),
            expect: Expect::Refusal,
            file: None,
        };
        let t = Instant::now();
        if let Err(e) = check(bin, &case, &case_path) {
            failures.push(format!("fixed {args:?}: {e}"));
            continue;
        }
        let out = Command::new(bin).args(*args).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        if !stderr.starts_with(want) {
            failures.push(format!(
                "fixed {args:?}: stderr {stderr:?}, expected to start with {want:?}"
            ));
        }
        assert!(t.elapsed() < 2 * LIMIT);
    }
    std::fs::remove_dir_all(&dir).ok();
    println!(
        "cli_fuzz: {count} invocations (seed {seed}) in {:.1} s: {ok} behaved ({refused} refused as they must), {} failures",
        start.elapsed().as_secs_f64(),
        failures.len()
    );
    assert!(failures.is_empty(), "{} failure(s):\n{}", failures.len(), failures.join("\n"));
}
