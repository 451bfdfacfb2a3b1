//! Limits: oversized or pathological programs give diagnostics, never a
//! panic, a stack overflow or a long compile.

use fitness_lang::limits::{
    MAX_DIAGNOSTICS, MAX_INSTRUCTIONS, MAX_LOCALS, MAX_NESTING_DEPTH, MAX_SOURCE_BYTES,
    MAX_STATEMENTS,
};
use fitness_lang::{compile, Diagnostic};

const NAMES: [&str; 3] = ["time", "x", "torso.x"];

fn errors(src: &str) -> Vec<Diagnostic> {
    match compile(src, &NAMES) {
        Ok(_) => panic!("compiled but should not: {:?}…", &src[..src.len().min(80)]),
        Err(d) => d,
    }
}

/// `fitness += ` followed by `n` opening parentheses, `1`, and `n` closing.
fn parens(n: usize) -> String {
    format!("fitness += {}1{}", "(".repeat(n), ")".repeat(n))
}

#[test]
fn source_size_is_bounded() {
    let src = format!("fitness += 1 {}", "#".repeat(MAX_SOURCE_BYTES));
    let d = errors(&src);
    assert_eq!(d.len(), 1);
    assert_eq!(
        (d[0].line, d[0].column, d[0].end_line, d[0].end_column),
        (1, 1, 1, 1)
    );
    assert!(d[0].message.contains("too long"), "{}", d[0].message);
    // 100k nested parentheses are refused by size before any parsing.
    assert_eq!(errors(&parens(100_000)).len(), 1);
}

#[test]
fn nesting_depth_is_bounded() {
    // The statement's expression is one level, each parenthesis one more.
    assert!(compile(&parens(MAX_NESTING_DEPTH - 1), &NAMES).is_ok());
    let d = errors(&parens(MAX_NESTING_DEPTH));
    assert_eq!(d.len(), 1, "{d:#?}");
    assert!(
        d[0].message.contains("nested too deeply"),
        "{}",
        d[0].message
    );
    // The error points at the first token past the limit.
    assert_eq!((d[0].line, d[0].column), (1, 12 + MAX_NESTING_DEPTH as u32));
    // As deep as the size limit allows, in every recursive construct.
    let n = MAX_SOURCE_BYTES / 2 - 20;
    for src in [
        parens(n / 2 - 10),
        format!("fitness += {}1", "-".repeat(n)),
        format!("fitness += {}1", "not ".repeat(n / 4)),
        format!("fitness += {}1", "!".repeat(n)),
        format!("fitness += {}1", "2^".repeat(n / 2)),
        format!("fitness += {}1", "1?".repeat(n / 4) + &":1".repeat(n / 4)),
        format!("fitness += {}1{}", "abs(".repeat(n / 4), ")".repeat(n / 4)),
        format!("fitness += {}", "(".repeat(n)),
    ] {
        let d = errors(&src);
        assert_eq!(d.len(), 1, "{d:#?}");
        assert!(
            d[0].message.contains("nested too deeply"),
            "{}",
            d[0].message
        );
    }
}

/// Mixed nesting of `n` constructs: parentheses, calls, unary minus, `^`.
fn mixed(n: usize) -> String {
    let mut src = String::from("fitness += ");
    for i in 0..n {
        src.push_str(["(", "max(1, ", "-(", "x ^ ("][i % 4]);
    }
    src.push('1');
    src.push_str(&")".repeat(n));
    src
}

#[test]
fn the_deepest_accepted_nesting_fits_a_small_stack() {
    // The most deeply nested mixed program that is accepted must compile on
    // a 256 KiB thread stack (browser workers have about 1 MiB), even in a
    // debug build.
    let n = (1..MAX_NESTING_DEPTH)
        .take_while(|&n| compile(&mixed(n), &NAMES).is_ok())
        .last()
        .expect("some nesting is accepted");
    assert!(n >= MAX_NESTING_DEPTH / 2, "{n}");
    assert!(compile(&mixed(n + 1), &NAMES).is_err());
    let handle = std::thread::Builder::new()
        .stack_size(256 * 1024)
        .spawn(move || compile(&mixed(n), &NAMES).is_ok())
        .expect("spawn");
    assert!(handle.join().expect("no stack overflow"));
}

#[test]
fn long_flat_expressions_are_loops_not_recursion() {
    // 8,000 terms of a left-associative chain: no recursion, folded to one
    // constant.
    let src = format!("fitness += 1{}", "+1".repeat(8_000));
    let p = compile(&src, &NAMES).expect("compiles");
    assert_eq!(p.instruction_count(), 2);
    let mut s = p.new_state();
    p.step(&[0.0; 3], &[0.0; 3], &mut s);
    assert_eq!(s.fitness(), 8_001.0);
}

#[test]
fn instruction_count_is_bounded() {
    // `fitness += x+x+…+x` with n `+x` is one load, n fused adds and the
    // update: n + 2 instructions.
    let src = |n: usize| format!("fitness += x{}", "+x".repeat(n));
    let p = compile(&src(MAX_INSTRUCTIONS - 2), &NAMES).expect("at the limit");
    assert_eq!(p.instruction_count(), MAX_INSTRUCTIONS);
    let d = errors(&src(MAX_INSTRUCTIONS - 1));
    assert_eq!(d.len(), 1);
    assert!(d[0].message.contains("too big"), "{}", d[0].message);
}

#[test]
fn statement_and_local_counts_are_bounded() {
    let src = "fitness += 1\n".repeat(MAX_STATEMENTS);
    assert!(compile(&src, &NAMES).is_ok());
    let src = "fitness += 1\n".repeat(MAX_STATEMENTS + 1);
    let d = errors(&src);
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].line, MAX_STATEMENTS as u32 + 1);
    let mut src: String = (0..=MAX_LOCALS)
        .map(|i| format!("let v{i} = {i}\n"))
        .collect();
    src.push_str("fitness += v0");
    let d = errors(&src);
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].line, MAX_LOCALS as u32 + 1);
    assert!(d[0].message.contains("too many locals"), "{}", d[0].message);
}

#[test]
fn diagnostics_are_capped() {
    let src = "fitness += ?\n".repeat(200);
    assert_eq!(errors(&src).len(), MAX_DIAGNOSTICS);
    // Many bad characters, each reported by the lexer.
    let src = format!("fitness += 1 {}", "@".repeat(5_000));
    assert_eq!(errors(&src).len(), MAX_DIAGNOSTICS);
    // Many unknown names on one line, each needing a suggestion search.
    let src = format!("fitness += {}", "torso.q + ".repeat(1_500) + "1");
    assert_eq!(errors(&src).len(), MAX_DIAGNOSTICS);
}

#[test]
fn long_names_are_refused() {
    let src = format!("fitness += {}", "a".repeat(100));
    let d = errors(&src);
    assert_eq!(d.len(), 1);
    assert_eq!((d[0].column, d[0].end_column), (12, 112));
    assert!(d[0].message.contains("limit is 64"), "{}", d[0].message);
}
