//! Diagnostics: exact positions and messages for typical mistakes.

use fitness_lang::{compile, Diagnostic};

const NAMES: [&str; 10] = [
    "time",
    "dt",
    "frame",
    "torso.x",
    "torso.y",
    "torso.up_y",
    "right_hand.y",
    "knee_l.angle_x",
    "foot_l.contact",
    "eye.distance",
];

fn errors(src: &str) -> Vec<Diagnostic> {
    match compile(src, &NAMES) {
        Ok(_) => panic!("{src:?} compiled but should not"),
        Err(d) => d,
    }
}

/// The single diagnostic of `src` as (line, column, end_line, end_column, message).
fn one(src: &str) -> (u32, u32, u32, u32, String) {
    let d = errors(src);
    assert_eq!(d.len(), 1, "{src:?}: {d:#?}");
    let d = &d[0];
    (
        d.line,
        d.column,
        d.end_line,
        d.end_column,
        d.message.clone(),
    )
}

fn at(
    line: u32,
    column: u32,
    end_line: u32,
    end_column: u32,
    message: &str,
) -> (u32, u32, u32, u32, String) {
    (line, column, end_line, end_column, message.to_string())
}

#[test]
fn the_paper_evaluators_compile() {
    for src in [
        "fitness += (torso.x - last.torso.x) * time",
        "fitness += right_hand.y * time",
        "fitness += torso.y * time   # Y is up here",
    ] {
        assert!(compile(src, &NAMES).is_ok(), "{src}");
    }
}

#[test]
fn unknown_names_get_suggestions() {
    assert_eq!(
        one("fitness += torso.z * time"),
        at(
            1,
            12,
            1,
            19,
            "unknown name 'torso.z'; did you mean 'torso.x'?"
        )
    );
    assert_eq!(
        one("fitness += last.torso.z"),
        at(
            1,
            12,
            1,
            24,
            "unknown name 'last.torso.z'; did you mean 'last.torso.x'?"
        )
    );
    assert_eq!(
        one("fitness += tiem"),
        at(1, 12, 1, 16, "unknown name 'tiem'; did you mean 'time'?")
    );
    assert_eq!(
        one("fitness += Torso.X"),
        at(
            1,
            12,
            1,
            19,
            "unknown name 'Torso.X'; did you mean 'torso.x'?"
        )
    );
    assert_eq!(
        one("fitness += speed"),
        at(1, 12, 1, 17, "unknown name 'speed'")
    );
    assert_eq!(
        one("fitness += torso"),
        at(
            1,
            12,
            1,
            17,
            "'torso' is not a value by itself; use one of torso.x, torso.y, torso.up_y"
        )
    );
    assert_eq!(
        one("fitness += last"),
        at(
            1,
            12,
            1,
            16,
            "'last' needs a name after it, as in 'last.torso.x'"
        )
    );
    assert_eq!(
        one("fitness += last.last.torso.x"),
        at(
            1,
            12,
            1,
            29,
            "only one frame back is kept: write 'last.NAME', not 'last.last.NAME'"
        )
    );
    assert_eq!(
        one("fitness += sqrt"),
        at(1, 12, 1, 16, "'sqrt' is a function; call it like sqrt(…)")
    );
    assert_eq!(
        one("fitness += sqr(2)"),
        at(1, 12, 1, 15, "unknown function 'sqr'; did you mean 'sqrt'?")
    );
    assert_eq!(
        one("fitness += time(2)"),
        at(
            1,
            12,
            1,
            16,
            "'time' is a value, not a function; to multiply write 'time * (…)'"
        )
    );
    assert_eq!(
        one("fitnes += 1"),
        at(1, 1, 1, 7, "unknown name 'fitnes'; did you mean 'fitness'?")
    );
}

#[test]
fn argument_counts() {
    assert_eq!(
        one("fitness += max(1)"),
        at(
            1,
            12,
            1,
            18,
            "'max' takes 2 or more arguments, as in max(a, b, ...), but got 1"
        )
    );
    assert_eq!(
        one("fitness += sqrt(1, 2)"),
        at(
            1,
            12,
            1,
            22,
            "'sqrt' takes 1 argument, as in sqrt(x), but got 2"
        )
    );
    assert_eq!(
        one("fitness += clamp(torso.x, 0)"),
        at(
            1,
            12,
            1,
            29,
            "'clamp' takes 3 arguments, as in clamp(x, low, high), but got 2"
        )
    );
    assert_eq!(
        one("fitness += abs()"),
        at(
            1,
            12,
            1,
            17,
            "'abs' takes 1 argument, as in abs(x), but got 0"
        )
    );
}

#[test]
fn syntax_errors() {
    assert_eq!(
        one("fitness += torso.x +"),
        at(1, 20, 1, 21, "expected an expression after '+'")
    );
    assert_eq!(
        one("fitness += (torso.x - last.torso.x"),
        at(
            1,
            35,
            1,
            35,
            "expected ')' to close the '(' at 1:12, found the end of the line"
        )
    );
    assert_eq!(
        one("fitness += max(1 2)"),
        at(
            1,
            18,
            1,
            19,
            "expected ',' or ')' in the call to 'max' opened at 1:15, found the number 2"
        )
    );
    assert_eq!(
        one("fitness += 2 torso.x"),
        at(1, 14, 1, 21, "expected an operator or the end of the line before 'torso.x'; is a '*' or '+' missing?")
    );
    assert_eq!(
        one("fitness += 2x"),
        at(1, 12, 1, 14, "'2x' is not a valid number: a number can't be followed directly by a letter; did you mean '2 * x'?")
    );
    assert_eq!(
        one("fitness += 1e"),
        at(
            1,
            12,
            1,
            14,
            "'1e' is not a valid number: an exponent needs digits, as in 1e-3"
        )
    );
    assert_eq!(
        one("fitness += 1e400"),
        at(1, 12, 1, 17, "the number '1e400' is too large")
    );
    assert_eq!(
        one("fitness += 1 < 2 < 3"),
        at(
            1,
            18,
            1,
            19,
            "comparisons can't be chained; write 'a < b and b < c'"
        )
    );
    assert_eq!(
        one("end if torso.y = 0\nfitness += 1"),
        at(
            1,
            16,
            1,
            17,
            "'=' sets a value; to compare two values use '=='"
        )
    );
    assert_eq!(
        one("fitness += torso.x)"),
        at(1, 19, 1, 20, "this ')' has no matching '('")
    );
    assert_eq!(
        one("fitness += torso.x > 0 ? 1"),
        at(1, 27, 1, 27, "expected ':' to go with the '?' at 1:24 (write 'condition ? a : b'), found the end of the line")
    );
    assert_eq!(
        one("fitness += if torso.x"),
        at(
            1,
            12,
            1,
            14,
            "'if' as a value needs parentheses: if(condition, a, b)"
        )
    );
    assert_eq!(
        one("fitness += 1 < not 0"),
        at(
            1,
            16,
            1,
            19,
            "'not' applies to everything after it, so here it needs parentheses: (not …)"
        )
    );
    assert_eq!(
        one("fitness += 1 @ 2"),
        at(1, 14, 1, 15, "unexpected character '@'")
    );
    assert_eq!(
        one("fitness += 1 & 2"),
        at(
            1,
            14,
            1,
            15,
            "unexpected character '&'; for 'and' write 'and' or '&&'"
        )
    );
}

#[test]
fn statement_errors() {
    assert_eq!(
        one("torso.x * time"),
        at(1, 1, 1, 15, "a line must start with 'fitness', 'let' or 'end'; to score this value write 'fitness += …' before it")
    );
    assert_eq!(
        one("fitness == 1"),
        at(1, 9, 1, 11, "'==' compares two values; to add to fitness write 'fitness += …', to set it 'fitness = …'")
    );
    assert_eq!(
        one("fitness 1"),
        at(
            1,
            9,
            1,
            10,
            "expected '+=', '-=' or '=' after 'fitness', found the number 1"
        )
    );
    assert_eq!(
        one("fitness += 1\nend torso.y < 0"),
        at(
            2,
            1,
            2,
            12,
            "'end' needs a condition, as in 'end if torso.y < 0.2'"
        )
    );
    assert_eq!(
        one("speed = torso.x\nfitness += 1"),
        at(1, 1, 1, 6, "to make a local value write 'let speed = …'")
    );
    assert_eq!(
        one("torso.x = 1\nfitness += 1"),
        at(
            1,
            1,
            1,
            8,
            "'torso.x' is a simulation value and can't be changed; only 'fitness' can be set"
        )
    );
    assert_eq!(
        one("last.torso.x = 1\nfitness += 1"),
        at(
            1,
            1,
            1,
            13,
            "'last.torso.x' is a simulation value and can't be changed; only 'fitness' can be set"
        )
    );
    assert_eq!(
        one("a.b = 1\nfitness += 1"),
        at(
            1,
            1,
            1,
            4,
            "'a.b' can't be set; only 'fitness' can be changed (locals are made with 'let')"
        )
    );
    assert_eq!(
        one("fitness += 1 fitness += 2"),
        at(1, 14, 1, 21, "expected the end of the line before 'fitness'; put each statement on its own line or separate them with ';'")
    );
    assert_eq!(
        one("let time = 1\nfitness += 1"),
        at(
            1,
            5,
            1,
            9,
            "'time' is already a simulation value; pick another name for the local"
        )
    );
    assert_eq!(
        one("let a.b = 1\nfitness += 1"),
        at(
            1,
            5,
            1,
            8,
            "a local name can't contain '.'; try 'let a_b = …'"
        )
    );
    assert_eq!(
        one("let end = 1\nfitness += 1"),
        at(
            1,
            5,
            1,
            8,
            "'end' is a reserved word and can't name a local"
        )
    );
    assert_eq!(
        one("let v += 1\nfitness += v"),
        at(1, 7, 1, 9, "a local is computed afresh every frame, so '+=' can't be used; write 'let v = …' (only 'fitness' accumulates)")
    );
    assert_eq!(
        one("let v = 1\nlet v = 2\nfitness += v"),
        at(
            2,
            5,
            2,
            6,
            "'v' is already defined on line 1; pick another name"
        )
    );
    assert_eq!(
        one("fitness += v\nlet v = 2"),
        at(
            1,
            12,
            1,
            13,
            "'v' is used before its definition on line 2; move that 'let' above this line"
        )
    );
    assert_eq!(
        one("let v = v + 1\nfitness += v"),
        at(1, 9, 1, 10, "'v' is used in its own definition; a local is computed afresh every frame (its previous value, 'last.v', can be used after this line)")
    );
    assert_eq!(
        one(""),
        at(
            1,
            1,
            1,
            1,
            "this evaluator never changes 'fitness'; add a line such as 'fitness += torso.x * dt'"
        )
    );
    assert_eq!(
        one("# only a comment\nlet a = 1\nend if a"),
        at(
            1,
            1,
            1,
            1,
            "this evaluator never changes 'fitness'; add a line such as 'fitness += torso.x * dt'"
        )
    );
}

#[test]
fn several_errors_in_one_pass_on_several_lines() {
    let src = "let speed = torso.x - last.torso.x\n\
               fitness += speed * tme\n\
               \n\
               fitness += max(speed)   # comment\n\
               fitness -= (1 +\n\
               end if torso.up_y < 0 and foot_l.contactt";
    let d = errors(src);
    let got: Vec<(u32, u32, u32, u32)> = d
        .iter()
        .map(|d| (d.line, d.column, d.end_line, d.end_column))
        .collect();
    assert_eq!(
        got,
        vec![
            (2, 20, 2, 23),
            (4, 12, 4, 22),
            (5, 15, 5, 16),
            (6, 27, 6, 42)
        ],
        "{d:#?}"
    );
    assert_eq!(d[0].message, "unknown name 'tme'; did you mean 'time'?");
    assert_eq!(d[2].message, "expected an expression after '+'");
    assert_eq!(
        d[3].message,
        "unknown name 'foot_l.contactt'; did you mean 'foot_l.contact'?"
    );
    // Two unknown names in one statement are both reported.
    let d = errors("fitness += aa + bb * torso.q");
    assert_eq!(d.len(), 3);
    assert_eq!(
        (d[2].line, d[2].column, d[2].message.as_str()),
        (1, 22, "unknown name 'torso.q'; did you mean 'torso.x'?")
    );
}

#[test]
fn columns_count_characters_not_bytes() {
    // 'é' is two bytes in UTF-8; the column of the following name must count
    // it as one character.
    assert_eq!(
        errors("fitness += 1 + é + torso.z")
            .iter()
            .map(|d| (d.column, d.end_column))
            .collect::<Vec<_>>(),
        vec![(16, 17), (20, 27)]
    );
    // Non-ASCII text in comments is fine, and CRLF line ends are accepted.
    let src = "# schöne Grüße 🦀\r\nfitness += torso.x # ✓\r\nfitness += torso.w\r\n";
    let d = errors(src);
    assert_eq!((d[0].line, d[0].column, d[0].end_column), (3, 12, 19));
    assert!(compile("# 🦀🦀\nfitness += 1 # ok ✓", &NAMES).is_ok());
}

#[test]
fn semicolons_separate_statements() {
    assert!(compile("let a = 1; fitness += a; end if a > 2;", &NAMES).is_ok());
    let d = errors("fitness += 1; fitness += torso.z");
    assert_eq!((d[0].line, d[0].column), (1, 26));
}

#[test]
fn diagnostics_render_and_serialise() {
    let src = "fitness += 1\nfitness += torso.z * time";
    let d = errors(src);
    assert_eq!(
        d[0].render(src),
        "2:12: unknown name 'torso.z'; did you mean 'torso.x'?\n\
         2 | fitness += torso.z * time\n  |            ^^^^^^^"
    );
    assert_eq!(
        d[0].to_string(),
        "2:12: unknown name 'torso.z'; did you mean 'torso.x'?"
    );
    let json = serde_json::to_string(&d[0]).expect("serialises");
    assert_eq!(
        json,
        r#"{"line":2,"column":12,"end_line":2,"end_column":19,"message":"unknown name 'torso.z'; did you mean 'torso.x'?"}"#
    );
}
