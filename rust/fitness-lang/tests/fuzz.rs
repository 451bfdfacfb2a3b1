//! Fuzz-style robustness: thousands of random texts (random bytes, random
//! soups of the language's tokens, random mutations of valid programs) never
//! panic, and always either compile to a program that runs with a finite
//! fitness or return at least one diagnostic whose span lies inside the text.

use fitness_lang::{compile, Diagnostic};

const NAMES: [&str; 9] = [
    "time",
    "dt",
    "frame",
    "torso.x",
    "torso.y",
    "torso.up_y",
    "knee_l.angle_x",
    "foot_l.contact",
    "x",
];

/// xorshift64*: a tiny deterministic generator, so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

const TOKENS: [&str; 70] = [
    "fitness",
    "+=",
    "-=",
    "=",
    "let",
    "end",
    "if",
    "when",
    "(",
    ")",
    ",",
    "?",
    ":",
    "+",
    "-",
    "*",
    "/",
    "%",
    "^",
    "<",
    "<=",
    ">",
    ">=",
    "==",
    "!=",
    "and",
    "or",
    "not",
    "!",
    "&&",
    "||",
    "true",
    "false",
    "1",
    "0.5",
    "1e-3",
    "2x",
    "1e",
    ".5",
    "1e999",
    "torso.x",
    "last.torso.x",
    "torso",
    "last",
    "last.",
    "fitness.x",
    "time",
    "x",
    "y",
    "v",
    "max",
    "min",
    "clamp",
    "sqrt",
    "abs",
    "atan2",
    "pi",
    "#",
    "\n",
    ";",
    " ",
    "\t",
    "\r\n",
    "é",
    "🦀",
    "@",
    ".",
    "\"",
    "let v =",
    "fitness +=",
];

const VALID: [&str; 6] = [
    "fitness += (torso.x - last.torso.x) * time",
    "fitness += torso.y * time # Y is up",
    "let speed = (torso.x - last.torso.x) / dt\nlet up = clamp(torso.up_y, 0, 1)\nfitness += speed * up * dt\nend if torso.up_y < 0.2 or frame > 900",
    "fitness -= 0.01 * abs(knee_l.angle_x - last.knee_l.angle_x); fitness += if(foot_l.contact, 0.1, 0)",
    "let a = max(x, 1, 2) ^ 2 % 3\nfitness = fitness + (a > 1 ? sqrt(a) : -a) + last.fitness * 0.5",
    "fitness += not (x == 1) and !(x != 2) || x >= 3 && x <= 4",
];

/// Checks one text: no panic, and a consistent outcome.
fn check(src: &str, outcomes: &mut [usize; 2]) {
    match compile(src, &NAMES) {
        Ok(p) => {
            outcomes[0] += 1;
            let mut s = p.new_state();
            let mut cur = [0.0f64; NAMES.len()];
            let mut last = cur;
            for f in 0..4 {
                for (i, v) in cur.iter_mut().enumerate() {
                    *v = (f * 7 + i) as f64 * 0.37 - 1.0;
                }
                cur[0] = f as f64 / 60.0;
                p.step(&cur, &last, &mut s);
                last = cur;
            }
            assert!(s.fitness().is_finite(), "{src:?}");
            for &i in p.used_names() {
                assert!(i < NAMES.len(), "{src:?}");
            }
        }
        Err(diags) => {
            outcomes[1] += 1;
            assert!(!diags.is_empty(), "{src:?}");
            for d in &diags {
                check_position(src, d);
            }
        }
    }
}

/// A diagnostic's span must start and end inside the text (a column may be
/// one past the last character of its line) and must not end before it starts.
fn check_position(src: &str, d: &Diagnostic) {
    let lines: Vec<usize> = src.split('\n').map(|l| l.chars().count()).collect();
    let inside = |line: u32, column: u32| {
        line >= 1
            && (line as usize) <= lines.len()
            && column >= 1
            && (column as usize) <= lines[line as usize - 1] + 1
    };
    assert!(!d.message.is_empty(), "{src:?}");
    assert!(inside(d.line, d.column), "{src:?}: {d:?}");
    assert!(inside(d.end_line, d.end_column), "{src:?}: {d:?}");
    assert!(
        (d.line, d.column) <= (d.end_line, d.end_column),
        "{src:?}: {d:?}"
    );
    // Rendering must not panic either.
    let _ = d.render(src);
}

/// Bytes the language uses, to bias random texts towards plausible ones.
const ALPHABET: &[u8] = b" +-*/()<>=!?:.,;#\nfitnessletendiftorsox0123456789e";

#[test]
fn random_bytes() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut outcomes = [0; 2];
    for _ in 0..4_000 {
        let len = rng.below(120);
        let bytes: Vec<u8> = (0..len)
            .map(|_| match rng.below(4) {
                // Mostly printable ASCII, so some texts get past the lexer.
                0 | 1 => ALPHABET[rng.below(ALPHABET.len())],
                2 => 0x20 + rng.below(95) as u8,
                _ => rng.next() as u8,
            })
            .collect();
        check(&String::from_utf8_lossy(&bytes), &mut outcomes);
    }
    assert!(outcomes[1] > 0);
}

#[test]
fn random_token_soups() {
    let mut rng = Rng(0x0bad_cafe_f00d_d00d);
    let mut outcomes = [0; 2];
    for i in 0..4_000 {
        let mut src = String::new();
        // Half start like a statement, so parsing gets deeper.
        if i % 2 == 0 {
            src.push_str(rng.pick(&["fitness += ", "let v = ", "end if ", "fitness = "]));
        }
        for _ in 0..rng.below(30) {
            src.push_str(rng.pick(&TOKENS));
            if rng.below(3) == 0 {
                src.push(' ');
            }
        }
        check(&src, &mut outcomes);
    }
    assert!(outcomes[0] > 0 && outcomes[1] > 0, "{outcomes:?}");
}

#[test]
fn random_mutations_of_valid_programs() {
    let mut rng = Rng(0x005e_ed0f_1e55_u64);
    let mut outcomes = [0; 2];
    for src in VALID {
        assert!(compile(src, &NAMES).is_ok(), "{src}");
    }
    for _ in 0..4_000 {
        let mut chars: Vec<char> = rng.pick(&VALID).chars().collect();
        for _ in 0..1 + rng.below(3) {
            let at = rng.below(chars.len() + 1);
            match rng.below(4) {
                0 if at < chars.len() => {
                    chars.remove(at);
                }
                1 => {
                    let token: Vec<char> = rng.pick(&TOKENS).chars().collect();
                    chars.splice(at..at, token);
                }
                2 if at < chars.len() => {
                    chars[at] = rng.pick(&TOKENS).chars().next().unwrap_or(' ');
                }
                _ => {
                    // Duplicate a slice, e.g. to unbalance parentheses.
                    let end = (at + rng.below(12)).min(chars.len());
                    let piece: Vec<char> = chars[at..end].to_vec();
                    chars.splice(at..at, piece);
                }
            }
        }
        let src: String = chars.into_iter().collect();
        check(&src, &mut outcomes);
    }
    assert!(outcomes[0] > 0 && outcomes[1] > 0, "{outcomes:?}");
}

/// A random expression over `leaves`, each leaf written by `leaf(i)`.
fn random_expr(
    rng: &mut Rng,
    depth: usize,
    leaf: &dyn Fn(usize) -> String,
    leaves: usize,
) -> String {
    if depth == 0 || rng.below(4) == 0 {
        return leaf(rng.below(leaves));
    }
    let sub = |rng: &mut Rng| random_expr(rng, depth - 1, leaf, leaves);
    match rng.below(6) {
        0 => {
            let op = rng.pick(&[
                "+", "-", "*", "/", "%", "^", "<", "<=", "==", "!=", "and", "or",
            ]);
            format!("({} {op} {})", sub(rng), sub(rng))
        }
        1 => format!(
            "({}({}))",
            rng.pick(&["-", "not ", "!", "abs", "sqrt", "sin", "exp", "tanh", "floor"]),
            sub(rng)
        ),
        2 => format!(
            "{}({}, {})",
            rng.pick(&["min", "max", "atan2", "hypot", "pow"]),
            sub(rng),
            sub(rng)
        ),
        3 => format!("clamp({}, {}, {})", sub(rng), sub(rng), sub(rng)),
        4 => format!("({} ? {} : {})", sub(rng), sub(rng), sub(rng)),
        _ => format!("if({}, {}, {})", sub(rng), sub(rng), sub(rng)),
    }
}

#[test]
fn constant_folding_matches_runtime_evaluation_bit_for_bit() {
    // The same random expression compiled twice: once over literal constants
    // (folded at compile time) and once over names holding those constants
    // (evaluated every frame). Both must give the same bits, or the same
    // non-finite verdict.
    let constants = [0.0, 1.0, -2.5, 0.3, 7.0, 1e-3, 100.0];
    let names: Vec<String> = (0..constants.len()).map(|i| format!("c{i}")).collect();
    let name_refs: Vec<&str> = names.iter().map(|n| n.as_str()).collect();
    let mut rng = Rng(0xf01d_f01d_f01d_f01d);
    let mut folded_away = 0;
    for _ in 0..1_500 {
        let shape = rng.next();
        // Parenthesised, since `-2.5 ^ y` is `-(2.5 ^ y)`.
        let literal = random_expr(
            &mut Rng(shape),
            5,
            &|i| format!("({:?})", constants[i]),
            constants.len(),
        );
        let named = random_expr(&mut Rng(shape), 5, &|i| names[i].clone(), constants.len());
        let run = |src: &str| {
            let p = compile(&format!("fitness = {src}"), &name_refs)
                .unwrap_or_else(|d| panic!("{src}: {d:?}"));
            let mut s = p.new_state();
            p.step(&constants, &constants, &mut s);
            (
                s.fitness().to_bits(),
                s.non_finite_count(),
                p.instruction_count(),
            )
        };
        let (a, b) = (run(&literal), run(&named));
        assert_eq!((a.0, a.1), (b.0, b.1), "{literal}\n{named}");
        if a.2 == 2 {
            folded_away += 1;
        }
    }
    assert!(folded_away > 1_000, "{folded_away}");
}
