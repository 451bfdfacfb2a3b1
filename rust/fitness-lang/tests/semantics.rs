//! What programs compute: operators, functions, precedence, `last.`, locals,
//! ending early, non-finite values, and the `Program` metadata.

use fitness_lang::{compile, render_all, Program, ProgramState};

const NAMES: [&str; 8] = [
    "time",
    "dt",
    "frame",
    "torso.x",
    "torso.y",
    "torso.up_y",
    "foot_l.contact",
    "x",
];

fn program(src: &str) -> Program {
    compile(src, &NAMES).unwrap_or_else(|d| panic!("{src:?}:\n{}", render_all(&d, src)))
}

/// The value of `expr` on one frame where `x` = 2.5, `torso.x` = 1 and
/// everything else 0, via `fitness = expr`. Panics if it is not finite.
fn value(expr: &str) -> f64 {
    let src = format!("fitness = {expr}");
    let p = program(&src);
    let mut s = p.new_state();
    let cur = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.5];
    p.step(&cur, &cur, &mut s);
    assert_eq!(s.non_finite_count(), 0, "{expr} is not finite");
    s.fitness()
}

/// Whether `expr` evaluates to a non-finite value (caught by `fitness =`).
fn non_finite(expr: &str) -> bool {
    let p = program(&format!("fitness = {expr}"));
    let mut s = p.new_state();
    p.step(&[0.0; 8], &[0.0; 8], &mut s);
    s.non_finite_count() == 1
}

fn assert_value(expr: &str, expected: f64) {
    let got = value(expr);
    assert_eq!(
        got.to_bits(),
        expected.to_bits(),
        "{expr}: got {got}, expected {expected}"
    );
}

#[test]
fn arithmetic_operators() {
    assert_value("1 + 2", 3.0);
    assert_value("5 - 7", -2.0);
    assert_value("3 * 4", 12.0);
    assert_value("1 / 4", 0.25);
    assert_value("7 % 3", 1.0);
    assert_value("-7 % 3", 2.0); // floored: sign of the divisor
    assert_value("7 % -3", -2.0);
    assert_value("7.5 % 2", 1.5);
    assert_value("2 ^ 10", 1024.0);
    assert_value("-x", -2.5);
    assert_value("+x", 2.5);
    assert_value("- -x", 2.5);
    assert_value("1e-3", 0.001);
    assert_value(".5 + 1.", 1.5);
    assert_value("2.5E+2", 250.0);
    assert!(non_finite("1 % 0"));
    assert!(non_finite("1 / 0"));
}

#[test]
fn precedence_and_associativity() {
    assert_value("1 + 2 * 3", 7.0);
    assert_value("(1 + 2) * 3", 9.0);
    assert_value("10 - 4 - 3", 3.0);
    assert_value("64 / 4 / 2", 8.0);
    assert_value("2 ^ 3 ^ 2", 512.0); // right associative
    assert_value("-2 ^ 2", -4.0); // ^ binds tighter than unary minus
    assert_value("2 ^ -1", 0.5);
    assert_value("2 * 3 ^ 2", 18.0);
    assert_value("1 + 2 < 4", 1.0);
    assert_value("not 1 < 0", 1.0); // not binds looser than comparisons
    assert_value("not 0 and 0", 0.0); // (not 0) and 0
    assert_value("not 0 + 1", 0.0); // `not` is loose, as in Python: not (0 + 1)
    assert_value("!0 + 1", 2.0); // `!` is tight, as in C: (!0) + 1
    assert_value("-!0", -1.0);
    assert_value("1 or 0 and 0", 1.0); // and binds tighter than or
    assert_value("0 ? 1 : 0 ? 2 : 3", 3.0); // ?: is right associative
    assert_value("1 ? 2 : 3 + 10", 2.0);
    assert_value("0 ? 2 : 3 + 10", 13.0);
    assert_value("7 % 4 * 2", 6.0);
}

#[test]
fn comparisons_and_logic_give_one_or_zero() {
    for (expr, want) in [
        ("1 < 2", 1.0),
        ("2 < 1", 0.0),
        ("2 <= 2", 1.0),
        ("3 <= 2", 0.0),
        ("3 > 2", 1.0),
        ("2 > 2", 0.0),
        ("2 >= 2", 1.0),
        ("1 >= 2", 0.0),
        ("2 == 2", 1.0),
        ("2 == 3", 0.0),
        ("2 != 3", 1.0),
        ("2 != 2", 0.0),
        ("1 and 2", 1.0),
        ("1 and 0", 0.0),
        ("0 or 0", 0.0),
        ("0 or -3", 1.0),
        ("not 0", 1.0),
        ("not 5", 0.0),
        ("1 && 1", 1.0),
        ("0 || 1", 1.0),
        ("!0", 1.0),
        ("!x", 0.0),
        ("true", 1.0),
        ("false", 0.0),
        ("true + true", 2.0),
        // NaN counts as false, and comparisons with NaN are false.
        ("not (0/0)", 1.0),
        ("(0/0) and 1", 0.0),
        ("(0/0) or 0", 0.0),
        ("(0/0) == (0/0)", 0.0),
        ("(0/0) != (0/0)", 1.0),
        ("(0/0) < 1", 0.0),
        ("if(0/0, 1, 2)", 2.0),
    ] {
        assert_value(expr, want);
    }
}

#[test]
fn every_builtin_function() {
    let x = 2.5f64;
    for (expr, want) in [
        ("abs(-3)", 3.0),
        ("abs(x)", x),
        ("sign(-2)", -1.0),
        ("sign(0)", 0.0),
        ("sign(x)", 1.0),
        ("floor(-1.5)", -2.0),
        ("ceil(-1.5)", -1.0),
        ("round(2.5)", 3.0),
        ("round(-2.5)", -3.0),
        ("trunc(-1.7)", -1.0),
        ("sqrt(x)", libm::sqrt(x)),
        ("exp(x)", libm::exp(x)),
        ("ln(x)", libm::log(x)),
        ("log(x)", libm::log(x)),
        ("log2(8)", 3.0),
        ("log10(1000)", libm::log10(1000.0)),
        ("sin(x)", libm::sin(x)),
        ("cos(x)", libm::cos(x)),
        ("tan(x)", libm::tan(x)),
        ("asin(0.5)", libm::asin(0.5)),
        ("acos(0.5)", libm::acos(0.5)),
        ("atan(x)", libm::atan(x)),
        ("sinh(x)", libm::sinh(x)),
        ("cosh(x)", libm::cosh(x)),
        ("tanh(x)", libm::tanh(x)),
        ("atan2(1, -1)", libm::atan2(1.0, -1.0)),
        ("hypot(3, 4)", 5.0),
        ("pow(x, 3)", libm::pow(x, 3.0)),
        ("x ^ 0.5", libm::pow(x, 0.5)),
        ("mod(-1, 4)", 3.0),
        ("min(3, 1)", 1.0),
        ("min(3, 1, -2, 5)", -2.0),
        ("max(3, 1)", 3.0),
        ("max(3, 1, 7, 5)", 7.0),
        ("clamp(5, 0, 1)", 1.0),
        ("clamp(-5, 0, 1)", 0.0),
        ("clamp(0.25, 0, 1)", 0.25),
        ("clamp(0.5, 1, 0)", 0.0), // low > high: high wins
        ("if(1, 2, 3)", 2.0),
        ("if(0, 2, 3)", 3.0),
        ("if(x > 2, 10, 20)", 10.0),
        ("pi", core::f64::consts::PI),
        ("tau", core::f64::consts::TAU),
    ] {
        assert_value(expr, want);
    }
    // min/max/clamp propagate NaN instead of hiding it.
    assert!(non_finite("max(0/0, 1)"));
    assert!(non_finite("min(1, 0/0)"));
    assert!(non_finite("clamp(0/0, 0, 1)"));
    assert!(non_finite("sqrt(-1)"));
    assert!(non_finite("ln(0)"));
    assert!(non_finite("sign(0/0)"));
}

#[test]
fn every_listed_function_compiles_with_its_signature() {
    for (name, help) in fitness_lang::builtin_functions() {
        let sig = help.split(':').next().unwrap_or("");
        assert!(sig.starts_with(&format!("{name}(")), "{name}: {help}");
        let args = sig[name.len() + 1..sig.len() - 1]
            .split(", ")
            .filter(|a| *a != "...")
            .count();
        let call = format!("fitness = {name}({})", vec!["0.5"; args].join(", "));
        program(&call);
    }
}

#[test]
fn names_read_their_slots_and_last_reads_the_previous_frame() {
    let p = program("fitness += (torso.x - last.torso.x) * time");
    assert!(p.uses_last());
    assert_eq!(p.used_names(), &[0, 3]);
    assert_eq!(p.used_last_names(), &[3]);
    let mut s = p.new_state();
    let mut frames = Vec::new();
    for f in 0..4 {
        let t = f as f64 * 0.5;
        frames.push([t, 0.5, f as f64, 1.0 + 2.0 * t * t, 0.0, 1.0, 0.0, 0.0]);
    }
    // First frame: last = current, so no displacement, whatever `last` holds.
    p.step(&frames[0], &[99.0; 8], &mut s);
    assert_eq!(s.fitness(), 0.0);
    let mut want = 0.0;
    for f in 1..4 {
        p.step(&frames[f], &frames[f - 1], &mut s);
        want += (frames[f][3] - frames[f - 1][3]) * frames[f][0];
    }
    assert_eq!(s.fitness(), want);
    assert_eq!(s.frames(), 4);
    // The paper's other evaluators need no previous frame.
    let p = program("fitness += torso.y * time");
    assert!(!p.uses_last());
    assert_eq!(p.used_names(), &[0, 4]);
}

#[test]
fn fitness_updates_and_reading_fitness() {
    let p =
        program("fitness += 2\nfitness -= 0.5\nfitness = fitness * 10; fitness += last.fitness");
    let mut s = p.new_state();
    p.step(&[0.0; 8], &[0.0; 8], &mut s);
    // (0 + 2 - 0.5) * 10 + 0 (fitness at the start of the frame)
    assert_eq!(s.fitness(), 15.0);
    p.step(&[0.0; 8], &[0.0; 8], &mut s);
    // (15 + 1.5) * 10 + 15
    assert_eq!(s.fitness(), 180.0);
    s.reset();
    assert_eq!(s.fitness(), 0.0);
    assert_eq!(s.frames(), 0);
    p.step(&[0.0; 8], &[0.0; 8], &mut s);
    assert_eq!(s.fitness(), 15.0);
}

#[test]
fn locals_and_their_last_values() {
    let p = program(
        "let speed = torso.x - last.torso.x\n\
         let jerk = abs(speed - last.speed)\n\
         fitness += speed - jerk",
    );
    let mut s = p.new_state();
    let xs = [0.0, 1.0, 3.0, 3.5];
    let frame = |x: f64| [0.0, 0.0, 0.0, x, 0.0, 0.0, 0.0, 0.0];
    let mut want = 0.0;
    let (mut last_x, mut last_speed) = (xs[0], 0.0);
    for (f, &x) in xs.iter().enumerate() {
        p.step(&frame(x), &frame(last_x), &mut s);
        let speed = x - last_x;
        let last = if f == 0 { speed } else { last_speed };
        want += speed - (speed - last).abs();
        last_x = x;
        last_speed = speed;
    }
    assert_eq!(s.fitness(), want);
    assert_eq!(want, 0.0 + (1.0 - 1.0) + (2.0 - 1.0) + (0.5 - 1.5));
}

#[test]
fn end_if_stops_the_frame_and_requests_the_end() {
    let p = program(
        "fitness += 1\nend if torso.up_y < 0 and frame > 1\nfitness += 10\nend when torso.y > 5",
    );
    assert!(p.can_end_early());
    let mut s = p.new_state();
    let up = |u: f64, f: f64, y: f64| [0.0, 0.0, f, 0.0, y, u, 0.0, 0.0];
    assert!(
        !p.step(&up(-1.0, 0.0, 0.0), &up(0.0, 0.0, 0.0), &mut s)
            .end_requested
    );
    assert_eq!(s.fitness(), 11.0);
    let out = p.step(&up(-1.0, 2.0, 0.0), &up(0.0, 0.0, 0.0), &mut s);
    assert!(out.end_requested);
    assert_eq!(
        s.fitness(),
        12.0,
        "statements after a true 'end if' do not run"
    );
    let out = p.step(&up(1.0, 3.0, 6.0), &up(0.0, 0.0, 0.0), &mut s);
    assert!(out.end_requested);
    assert_eq!(
        s.fitness(),
        23.0,
        "the last statement ends after the others ran"
    );
    assert!(!program("fitness += 1").can_end_early());
}

#[test]
fn non_finite_values_are_skipped_and_counted() {
    let p = program("fitness += 1\nfitness += 1 / torso.x\nfitness += torso.y\nend if torso.up_y");
    let mut s = p.new_state();
    let nan = f64::NAN;
    // 1/0 = inf is skipped (line 2); torso.y = NaN is skipped (line 3); a
    // NaN end condition does not end (line 4).
    let out = p.step(&[0.0, 0.0, 0.0, 0.0, nan, nan, 0.0, 0.0], &[0.0; 8], &mut s);
    assert!(!out.end_requested);
    assert_eq!(s.fitness(), 1.0);
    assert_eq!(s.non_finite_count(), 3);
    let first = s.first_non_finite().expect("an event");
    assert_eq!((first.line, first.frame), (2, 0));
    // A finite frame afterwards works normally; the first event is kept.
    let out = p.step(&[0.0, 0.0, 0.0, 2.0, 1.0, 1.0, 0.0, 0.0], &[0.0; 8], &mut s);
    assert!(out.end_requested);
    assert_eq!(s.fitness(), 1.0 + 1.0 + 0.5 + 1.0);
    assert_eq!(s.non_finite_count(), 3);
    assert_eq!(s.first_non_finite().map(|e| e.line), Some(2));
    // Overflow of the total is caught too: fitness stays finite.
    let p = program("fitness += 1e308");
    let mut s = p.new_state();
    for _ in 0..3 {
        p.step(&[0.0; 8], &[0.0; 8], &mut s);
    }
    assert_eq!(s.fitness(), 1e308);
    assert_eq!(s.non_finite_count(), 2);
    assert_eq!(s.first_non_finite().map(|e| e.frame), Some(1));
    // Infinity is a valid (true) end condition, not a non-finite event.
    let p = program("fitness += 1\nend if 1 / torso.x");
    let mut s = p.new_state();
    assert!(p.step(&[0.0; 8], &[0.0; 8], &mut s).end_requested);
    assert_eq!(s.non_finite_count(), 0);
    s.reset();
    assert_eq!(s.non_finite_count(), 0);
    assert_eq!(s.first_non_finite(), None);
}

#[test]
fn short_slot_arrays_read_nan_instead_of_panicking() {
    let p = program("fitness += x + 1\nfitness += 1");
    let mut s = p.new_state();
    p.step(&[], &[], &mut s);
    assert_eq!(s.fitness(), 1.0);
    assert_eq!(s.non_finite_count(), 1);
}

#[test]
fn a_state_from_another_program_is_resized() {
    let small = program("fitness += 1");
    let big = program("let a = 1\nlet b = a + 2\nfitness += (a + (b * (a + (b - (1 + torso.x)))))");
    let mut s: ProgramState = small.new_state();
    big.step(&[0.0; 8], &[0.0; 8], &mut s);
    // a = 1, b = 3: 1 + 3 * (1 + (3 - 1)) = 10
    assert_eq!(s.fitness(), 10.0);
}

#[test]
fn constant_folding_keeps_exact_results() {
    // `sin(1) * 2` folded at compile time must equal the runtime result.
    let folded = program("fitness = sin(1) * 2 + 0.1");
    let runtime = program("fitness = sin(x) * 2 + 0.1");
    assert!(folded.instruction_count() < runtime.instruction_count());
    assert_eq!(folded.instruction_count(), 2);
    let (mut a, mut b) = (folded.new_state(), runtime.new_state());
    let cur = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    folded.step(&cur, &cur, &mut a);
    runtime.step(&cur, &cur, &mut b);
    assert_eq!(a.fitness().to_bits(), b.fitness().to_bits());
}

#[test]
fn duplicate_names_resolve_to_the_first_slot_and_odd_names_are_ignored() {
    let names = ["a", "a", "bad name", "last.x", "ok"];
    let p = compile("fitness += a + ok", &names).expect("compiles");
    assert_eq!(p.used_names(), &[0, 4]);
    assert!(fitness_lang::is_valid_name("knee_l.angle_x"));
    assert!(!fitness_lang::is_valid_name("bad name"));
    assert!(!fitness_lang::is_valid_name("1x"));
    assert!(!fitness_lang::is_valid_name("a..b"));
}

#[test]
fn evaluation_is_deterministic_and_programs_are_shareable() {
    fn assert_shareable<T: Clone + Send + Sync>() {}
    assert_shareable::<Program>();
    let src = "let s = sin(torso.x) * exp(-time) + atan2(torso.y, 0.3)\nfitness += s ^ 2 + tanh(s) - hypot(s, 1) % 0.7";
    let p = program(src);
    let run = |p: &Program| {
        let mut s = p.new_state();
        for f in 0..200 {
            let t = f as f64 / 60.0;
            let cur = [
                t,
                1.0 / 60.0,
                f as f64,
                libm::sin(t * 3.0),
                t * 0.1,
                1.0,
                0.0,
                0.0,
            ];
            p.step(&cur, &cur, &mut s);
        }
        s.fitness().to_bits()
    };
    let here = run(&p);
    let there = std::thread::spawn({
        let p = p.clone();
        move || run(&p)
    })
    .join()
    .expect("thread");
    assert_eq!(here, there);
    assert_eq!(here, run(&program(src)));
}
