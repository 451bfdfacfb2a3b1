//! The parser and compiler: tokens to bytecode in one pass, with diagnostics.
//!
//! A hand-written recursive-descent parser (precedence climbing) that emits
//! postfix bytecode directly as it recognises each operator, so there is no
//! syntax tree: left-associative chains such as `1+1+1+…` are loops, not
//! recursion, and the only recursion (parentheses, calls, prefix operators,
//! `^`, `?:`) is capped at [`MAX_NESTING_DEPTH`]. Constants are folded by a
//! peephole rule: an operator whose operands are all constants is replaced
//! by its value (computed by the same code the evaluator runs). A second
//! peephole rule fuses a binary operator with a right operand that is a
//! single load (`x * dt`), saving one dispatch per frame.
//!
//! Errors are collected, not thrown. A syntax error abandons the rest of its
//! statement (the next line or `;` starts afresh); a name or argument-count
//! error is recorded and parsing continues, so one pass reports every
//! independent mistake.
//!
//! Grammar, loosest binding first:
//! ```text
//! statement := 'fitness' ('+=' | '-=' | '=') expr
//!            | 'let' NAME '=' expr
//!            | 'end' ('if' | 'when') expr
//! expr      := or ('?' expr ':' expr)?
//! or        := and (('or' | '||') and)*
//! and       := not (('and' | '&&') not)*
//! not       := 'not' not | compare
//! compare   := sum (('<' | '<=' | '>' | '>=' | '==' | '!=') sum)?
//! sum       := product (('+' | '-') product)*
//! product   := unary (('*' | '/' | '%') unary)*
//! unary     := ('-' | '+' | '!') unary | power
//! power     := atom ('^' unary)?
//! atom      := NUMBER | NAME | 'fitness' | 'true' | 'false'
//!            | NAME '(' (expr (',' expr)*)? ')' | 'if' '(' expr ',' expr ',' expr ')'
//!            | '(' expr ')'
//! ```
//!
//! `not` binds loosely, as in Python (`not a < b` is `not (a < b)`), while
//! its alias `!` binds tightly, as in C and JavaScript (`!a < b` is
//! `(!a) < b`), so each reads the way its users expect.

use std::collections::BTreeMap;

use crate::builtins::{self, Bin, FnKind, Un, BUILTIN_CONSTANTS};
use crate::diagnostic::{Diagnostic, Span};
use crate::lexer::{self, Keyword, Punct, TokKind, Token, KEYWORDS};
use crate::limits::{
    MAX_DIAGNOSTICS, MAX_INSTRUCTIONS, MAX_LOCALS, MAX_NESTING_DEPTH, MAX_SOURCE_BYTES,
    MAX_STATEMENTS,
};
use crate::program::{Op, Program};
use crate::suggest;

/// A syntax error was recorded; abandon the current statement.
struct Stop;

type Parse = Result<(), Stop>;

/// A `let` local.
struct Local {
    name: String,
    line: u32,
}

/// How a `fitness` statement changes the total.
#[derive(Clone, Copy)]
enum Update {
    Add,
    Sub,
    Set,
}

struct Compiler<'s, 'n> {
    src: &'s str,
    toks: Vec<Token>,
    pos: usize,
    names: &'n [&'n str],
    /// Simulation name to slot; the first of duplicate names wins.
    by_name: BTreeMap<&'n str, u32>,
    locals: Vec<Local>,
    /// Every `let NAME` in the source with its line, to explain uses of a
    /// local before its definition.
    all_lets: Vec<(&'s str, u32)>,
    /// The local being defined by the current `let`, to explain self-reference.
    defining: Option<&'s str>,
    code: Vec<Op>,
    diags: Vec<Diagnostic>,
    depth: usize,
    statement_lines: Vec<u32>,
    used_cur: Vec<bool>,
    used_last: Vec<bool>,
    keeps_last_locals: bool,
    saw_fitness_statement: bool,
    can_end_early: bool,
}

/// Compiles an evaluator against the simulation's value names.
///
/// `names` are the values the simulation offers each frame (`torso.x`,
/// `time`, …), in slot order: the `cur`/`last` arrays given to
/// [`Program::step`] are indexed the same way. Names should satisfy
/// [`crate::is_valid_name`]; others (and names that start with `last.` or
/// equal a keyword) cannot be referenced. The first of duplicate names wins.
///
/// Returns every problem found (up to [`MAX_DIAGNOSTICS`]), sorted by
/// position. A program that never changes `fitness` is an error, since
/// evolving against a constant fitness is pointless; an empty text is
/// therefore an error too.
pub fn compile(source: &str, names: &[&str]) -> Result<Program, Vec<Diagnostic>> {
    if source.len() > MAX_SOURCE_BYTES {
        return Err(vec![Diagnostic::new(
            Span::START,
            format!(
                "the evaluator is too long: {} bytes, the limit is {MAX_SOURCE_BYTES}",
                source.len()
            ),
        )]);
    }
    let mut diags = Vec::new();
    let toks = lexer::lex(source, &mut diags);
    let mut by_name = BTreeMap::new();
    for (i, name) in names.iter().enumerate() {
        if let Ok(slot) = u32::try_from(i) {
            by_name.entry(*name).or_insert(slot);
        }
    }
    let mut c = Compiler {
        src: source,
        toks,
        pos: 0,
        names,
        by_name,
        locals: Vec::new(),
        all_lets: Vec::new(),
        defining: None,
        code: Vec::new(),
        diags,
        depth: 0,
        statement_lines: Vec::new(),
        used_cur: vec![false; names.len()],
        used_last: vec![false; names.len()],
        keeps_last_locals: false,
        saw_fitness_statement: false,
        can_end_early: false,
    };
    c.collect_lets();
    c.program();
    c.finish()
}

/// Whether a token can begin an expression.
fn starts_expression(kind: TokKind) -> bool {
    matches!(
        kind,
        TokKind::Num(_)
            | TokKind::Name
            | TokKind::Kw(Keyword::Fitness | Keyword::True | Keyword::False | Keyword::If)
            | TokKind::Kw(Keyword::Not)
            | TokKind::Punct(Punct::LParen | Punct::Minus | Punct::Plus | Punct::Bang)
    )
}

fn comparison(kind: TokKind) -> Option<Bin> {
    match kind {
        TokKind::Punct(Punct::Lt) => Some(Bin::Lt),
        TokKind::Punct(Punct::Le) => Some(Bin::Le),
        TokKind::Punct(Punct::Gt) => Some(Bin::Gt),
        TokKind::Punct(Punct::Ge) => Some(Bin::Ge),
        TokKind::Punct(Punct::EqEq) => Some(Bin::Eq),
        TokKind::Punct(Punct::Ne) => Some(Bin::Ne),
        _ => None,
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    if n == 1 {
        format!("{n} {one}")
    } else {
        format!("{n} {many}")
    }
}

impl<'s, 'n> Compiler<'s, 'n> {
    // ----- tokens -----

    fn peek(&self) -> Token {
        self.toks[self.pos.min(self.toks.len() - 1)]
    }

    fn peek_at(&self, ahead: usize) -> Token {
        self.toks[(self.pos + ahead).min(self.toks.len() - 1)]
    }

    fn advance(&mut self) -> Token {
        let t = self.peek();
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
        t
    }

    fn text(&self, t: Token) -> &'s str {
        &self.src[t.start..t.end]
    }

    /// How a token reads in a message: `'torso.x'`, `the number 3`,
    /// `the end of the line`.
    fn describe(&self, t: Token) -> String {
        match t.kind {
            TokKind::Num(_) => format!("the number {}", self.text(t)),
            TokKind::Name => format!("'{}'", self.text(t)),
            TokKind::Kw(k) => format!("'{}'", k.text()),
            TokKind::Punct(p) => format!("'{}'", p.text()),
            TokKind::Newline => "the end of the line".to_string(),
            TokKind::Semicolon => "';'".to_string(),
            TokKind::Error => format!("'{}'", self.text(t)),
            // Also the end of the last line; beginners think in lines.
            TokKind::Eof => "the end of the line".to_string(),
        }
    }

    fn at_statement_end(&self) -> bool {
        matches!(
            self.peek().kind,
            TokKind::Newline | TokKind::Semicolon | TokKind::Eof
        )
    }

    // ----- diagnostics -----

    fn error(&mut self, span: Span, message: impl Into<String>) {
        if self.diags.len() < MAX_DIAGNOSTICS {
            self.diags.push(Diagnostic::new(span, message));
        }
    }

    /// Records an error and abandons the statement.
    fn fail<T>(&mut self, span: Span, message: impl Into<String>) -> Result<T, Stop> {
        self.error(span, message);
        Err(Stop)
    }

    /// Like [`Self::fail`] but builds the message out of line: the parser
    /// recurses through the expression functions, and keeping `format!`
    /// temporaries out of their frames keeps the stack per nesting level small.
    #[cold]
    #[inline(never)]
    fn fail_with(&mut self, span: Span, message: impl FnOnce(&Self) -> String) -> Parse {
        let message = message(self);
        self.fail(span, message)
    }

    /// A span for an error about an unexpected token: the token itself, or a
    /// point at the end of the line for a line break or the end.
    fn found_span(t: Token) -> Span {
        match t.kind {
            TokKind::Newline | TokKind::Eof => t.span.point(),
            _ => t.span,
        }
    }

    // ----- code -----

    /// Appends an instruction, folding it into a constant when all the
    /// values it pops are constants just pushed.
    fn emit(&mut self, op: Op) {
        let pops = match op {
            Op::Un(_) | Op::Bin(_) | Op::Select | Op::Clamp => op.stack_effect().0,
            _ => 0,
        };
        let n = self.code.len();
        if pops > 0 && n >= pops {
            let mut args = [0.0f64; 3];
            let all_const = self.code[n - pops..]
                .iter()
                .zip(args.iter_mut())
                .all(|(o, slot)| match o {
                    Op::Const(v) => {
                        *slot = *v;
                        true
                    }
                    _ => false,
                });
            if all_const {
                let value = match op {
                    Op::Un(u) => builtins::un(u, args[0]),
                    Op::Bin(b) => builtins::bin(b, args[0], args[1]),
                    Op::Select => builtins::select(args[0], args[1], args[2]),
                    _ => builtins::clamp(args[0], args[1], args[2]),
                };
                self.code.truncate(n - pops);
                self.code.push(Op::Const(value));
                return;
            }
        }
        // A binary operator whose right operand is a single load takes it
        // directly (the load is the whole operand, since it pops nothing).
        if let (Op::Bin(b), Some(&right)) = (op, self.code.last()) {
            let fused = match right {
                Op::Const(v) => Some(Op::BinConst(b, v)),
                Op::Cur(i) => Some(Op::BinCur(b, i)),
                Op::Last(i) => Some(Op::BinLast(b, i)),
                Op::Local(i) => Some(Op::BinLocal(b, i)),
                _ => None,
            };
            if let Some(fused) = fused {
                self.code.pop();
                self.code.push(fused);
                return;
            }
        }
        self.code.push(op);
    }

    // ----- program and statements -----

    /// Records every `let NAME` up front, for "used before its definition".
    fn collect_lets(&mut self) {
        for w in self.toks.windows(2) {
            if w[0].kind == TokKind::Kw(Keyword::Let) && w[1].kind == TokKind::Name {
                self.all_lets
                    .push((&self.src[w[1].start..w[1].end], w[1].span.start.line));
            }
        }
    }

    fn program(&mut self) {
        let mut statements = 0usize;
        loop {
            if self.diags.len() >= MAX_DIAGNOSTICS {
                return;
            }
            let t = self.peek();
            match t.kind {
                TokKind::Eof => return,
                TokKind::Newline | TokKind::Semicolon => {
                    self.advance();
                    continue;
                }
                _ => {}
            }
            statements += 1;
            if statements > MAX_STATEMENTS {
                self.error(
                    t.span,
                    format!("too many statements: the limit is {MAX_STATEMENTS}"),
                );
                return;
            }
            let code_before = self.code.len();
            self.depth = 0;
            self.defining = None;
            if self.statement().is_err() {
                self.code.truncate(code_before);
                while !self.at_statement_end() {
                    self.advance();
                }
            }
            if self.code.len() > MAX_INSTRUCTIONS {
                self.error(
                    t.span,
                    format!(
                        "the evaluator is too big to run every frame: more than {MAX_INSTRUCTIONS} operations"
                    ),
                );
                return;
            }
        }
    }

    fn statement(&mut self) -> Parse {
        let first = self.peek();
        let index = self.statement_lines.len() as u32;
        match first.kind {
            TokKind::Kw(Keyword::Fitness) => {
                self.advance();
                self.saw_fitness_statement = true;
                let op = self.advance();
                let update = match op.kind {
                    TokKind::Punct(Punct::PlusAssign) => Update::Add,
                    TokKind::Punct(Punct::MinusAssign) => Update::Sub,
                    TokKind::Punct(Punct::Assign) => Update::Set,
                    TokKind::Punct(Punct::EqEq) => {
                        return self.fail(
                            op.span,
                            "'==' compares two values; to add to fitness write 'fitness += …', to set it 'fitness = …'",
                        )
                    }
                    TokKind::Error => return Err(Stop),
                    _ => {
                        return self.fail(
                            Self::found_span(op),
                            format!(
                                "expected '+=', '-=' or '=' after 'fitness', found {}",
                                self.describe(op)
                            ),
                        )
                    }
                };
                self.operand_after(op, Self::expr)?;
                self.end_of_statement()?;
                self.statement_lines.push(first.span.start.line);
                self.emit(match update {
                    Update::Add => Op::FitnessAdd(index),
                    Update::Sub => Op::FitnessSub(index),
                    Update::Set => Op::FitnessSet(index),
                });
                Ok(())
            }
            TokKind::Kw(Keyword::Let) => self.let_statement(),
            TokKind::Kw(Keyword::End) => {
                self.advance();
                let kw = self.advance();
                if !matches!(kw.kind, TokKind::Kw(Keyword::If | Keyword::When)) {
                    return self.fail(
                        first.span.to(Self::found_span(kw)),
                        "'end' needs a condition, as in 'end if torso.y < 0.2'",
                    );
                }
                self.operand_after(kw, Self::expr)?;
                self.end_of_statement()?;
                self.statement_lines.push(first.span.start.line);
                self.can_end_early = true;
                self.emit(Op::EndIf(index));
                Ok(())
            }
            TokKind::Error => Err(Stop),
            TokKind::Name => self.misplaced_name_statement(first),
            _ => {
                let span = self.rest_of_statement_span(first);
                let hint = match first.kind {
                    TokKind::Kw(Keyword::If) => {
                        "; for a condition write 'fitness += if(condition, a, b)' or 'end if condition'"
                    }
                    k if starts_expression(k) => {
                        "; to score this value write 'fitness += …' before it"
                    }
                    _ => "",
                };
                self.fail(
                    span,
                    format!(
                        "a line must start with 'fitness', 'let' or 'end', not {}{hint}",
                        self.describe(first)
                    ),
                )
            }
        }
    }

    /// The span from `first` to the last token before the statement's end.
    fn rest_of_statement_span(&self, first: Token) -> Span {
        let mut last = first;
        let mut i = self.pos;
        while let Some(t) = self.toks.get(i) {
            if matches!(t.kind, TokKind::Newline | TokKind::Semicolon | TokKind::Eof) {
                break;
            }
            last = *t;
            i += 1;
        }
        first.span.to(last.span)
    }

    /// A line starting with a name: a misspelt `fitness`, a missing `let`,
    /// an attempt to set a simulation value, or a bare expression.
    fn misplaced_name_statement(&mut self, first: Token) -> Parse {
        let name = self.text(first);
        let next = self.peek_at(1);
        let assigns = matches!(
            next.kind,
            TokKind::Punct(Punct::Assign | Punct::PlusAssign | Punct::MinusAssign)
        );
        if !assigns {
            let span = self.rest_of_statement_span(first);
            return self.fail(
                span,
                "a line must start with 'fitness', 'let' or 'end'; to score this value write 'fitness += …' before it",
            );
        }
        let base = name.strip_prefix("last.").unwrap_or(name);
        let message = if suggest::distance(name, "fitness", 2).is_some() {
            format!("unknown name '{name}'; did you mean 'fitness'?")
        } else if self.by_name.contains_key(base) {
            format!(
                "'{name}' is a simulation value and can't be changed; only 'fitness' can be set"
            )
        } else if self.locals.iter().any(|l| l.name == name) {
            format!("the local '{name}' can't be changed after its 'let'; use a new name")
        } else if next.kind == TokKind::Punct(Punct::Assign) && !name.contains('.') {
            format!("to make a local value write 'let {name} = …'")
        } else if next.kind == TokKind::Punct(Punct::Assign) {
            format!(
                "'{name}' can't be set; only 'fitness' can be changed (locals are made with 'let')"
            )
        } else {
            format!(
                "only 'fitness' can be changed with '{}'",
                self.describe(next).trim_matches('\'')
            )
        };
        self.fail(first.span, message)
    }

    fn let_statement(&mut self) -> Parse {
        let let_tok = self.advance();
        let name_tok = self.advance();
        let name = self.text(name_tok);
        let name_ok = match name_tok.kind {
            TokKind::Name => {
                let problem = self.local_name_problem(name);
                if let Some(p) = &problem {
                    self.error(name_tok.span, p.clone());
                }
                problem.is_none()
            }
            TokKind::Kw(k) => {
                let problem = format!("'{}' is a reserved word and can't name a local", k.text());
                self.error(name_tok.span, problem);
                false
            }
            TokKind::Error => return Err(Stop),
            _ => {
                return self.fail(
                    let_tok.span.to(Self::found_span(name_tok)),
                    format!(
                        "expected a name after 'let', found {}",
                        self.describe(name_tok)
                    ),
                )
            }
        };
        self.defining = Some(name);
        let parsed = self.let_value(name);
        self.defining = None;
        if !name_ok {
            return parsed;
        }
        if self.locals.len() >= MAX_LOCALS {
            return self.fail(
                name_tok.span,
                format!("too many locals: the limit is {MAX_LOCALS}"),
            );
        }
        // Defined even if the rest of the line had an error, so that later
        // uses do not add "unknown name" noise.
        let slot = self.locals.len() as u32;
        self.locals.push(Local {
            name: name.to_string(),
            line: name_tok.span.start.line,
        });
        parsed?;
        self.emit(Op::Store(slot));
        Ok(())
    }

    /// Why `name` can't name a new local, if it can't.
    fn local_name_problem(&self, name: &str) -> Option<String> {
        if name.contains('.') {
            Some(format!(
                "a local name can't contain '.'; try 'let {} = …'",
                name.replace('.', "_")
            ))
        } else if name == "last" {
            Some("'last' is reserved for previous-frame values, as in 'last.torso.x'".to_string())
        } else if self.by_name.contains_key(name) {
            Some(format!(
                "'{name}' is already a simulation value; pick another name for the local"
            ))
        } else if BUILTIN_CONSTANTS.iter().any(|(c, _)| *c == name) {
            Some(format!(
                "'{name}' is a built-in constant; pick another name"
            ))
        } else {
            self.locals.iter().find(|l| l.name == name).map(|prev| {
                format!(
                    "'{name}' is already defined on line {}; pick another name",
                    prev.line
                )
            })
        }
    }

    /// `= expr` and the end of a `let` statement.
    fn let_value(&mut self, name: &str) -> Parse {
        let eq = self.advance();
        match eq.kind {
            TokKind::Punct(Punct::Assign) => {}
            TokKind::Punct(Punct::PlusAssign | Punct::MinusAssign) => {
                return self.fail(
                    eq.span,
                    format!(
                        "a local is computed afresh every frame, so '{}' can't be used; write 'let {name} = …' (only 'fitness' accumulates)",
                        self.describe(eq).trim_matches('\'')
                    ),
                )
            }
            TokKind::Error => return Err(Stop),
            _ => {
                return self.fail(
                    Self::found_span(eq),
                    format!("expected '=' after 'let {name}', found {}", self.describe(eq)),
                )
            }
        }
        self.operand_after(eq, Self::expr)?;
        self.end_of_statement()
    }

    fn end_of_statement(&mut self) -> Parse {
        let t = self.peek();
        match t.kind {
            TokKind::Newline | TokKind::Semicolon => {
                self.advance();
                Ok(())
            }
            TokKind::Eof => Ok(()),
            TokKind::Error => Err(Stop),
            TokKind::Punct(Punct::RParen) => self.fail(t.span, "this ')' has no matching '('"),
            TokKind::Punct(Punct::Assign) => self.fail(
                t.span,
                "'=' sets a value; to compare two values use '=='",
            ),
            TokKind::Punct(Punct::Colon) => {
                self.fail(t.span, "this ':' has no matching '?' (write 'condition ? a : b')")
            }
            TokKind::Punct(Punct::Comma) => self.fail(
                t.span,
                "',' separates the arguments of a function call, as in max(a, b)",
            ),
            TokKind::Kw(Keyword::Fitness | Keyword::Let | Keyword::End) => self.fail(
                t.span,
                format!(
                    "expected the end of the line before {}; put each statement on its own line or separate them with ';'",
                    self.describe(t)
                ),
            ),
            k if starts_expression(k) => self.fail(
                t.span,
                format!(
                    "expected an operator or the end of the line before {}; is a '*' or '+' missing?",
                    self.describe(t)
                ),
            ),
            _ => {
                let message = format!("expected the end of the line, found {}", self.describe(t));
                self.fail(t.span, message)
            }
        }
    }

    // ----- expressions -----

    /// Counts one level of nesting; fails past [`MAX_NESTING_DEPTH`].
    fn enter(&mut self) -> Parse {
        if self.depth >= MAX_NESTING_DEPTH {
            let span = self.peek().span;
            return self.fail_with(span, |_| {
                format!("this is nested too deeply: more than {MAX_NESTING_DEPTH} levels of parentheses, calls or operators")
            });
        }
        self.depth += 1;
        Ok(())
    }

    /// Parses the operand of operator `op` with `parse`, first checking that
    /// one is there, for "expected an expression after '+'".
    fn operand_after(&mut self, op: Token, parse: fn(&mut Self) -> Parse) -> Parse {
        let next = self.peek();
        if !starts_expression(next.kind) && next.kind != TokKind::Error {
            let at_end = matches!(next.kind, TokKind::Newline | TokKind::Eof);
            let span = if at_end { op.span } else { next.span };
            return self.fail_with(span, |c| {
                let what = match op.kind {
                    TokKind::Kw(k) => k.text(),
                    TokKind::Punct(p) => p.text(),
                    _ => c.text(op),
                };
                if at_end {
                    format!("expected an expression after '{what}'")
                } else {
                    format!(
                        "expected an expression after '{what}', found {}",
                        c.describe(next)
                    )
                }
            });
        }
        parse(self)
    }

    fn expr(&mut self) -> Parse {
        self.enter()?;
        let r = self.ternary();
        self.depth -= 1;
        r
    }

    fn ternary(&mut self) -> Parse {
        self.or()?;
        if self.peek().kind != TokKind::Punct(Punct::Question) {
            return Ok(());
        }
        let q = self.advance();
        self.operand_after(q, Self::expr)?;
        let colon = self.peek();
        if colon.kind != TokKind::Punct(Punct::Colon) {
            if colon.kind == TokKind::Error {
                return Err(Stop);
            }
            let (l, col) = (q.span.start.line, q.span.start.column);
            return self.fail_with(Self::found_span(colon), |c| {
                format!(
                    "expected ':' to go with the '?' at {l}:{col} (write 'condition ? a : b'), found {}",
                    c.describe(colon)
                )
            });
        }
        self.advance();
        self.operand_after(colon, Self::expr)?;
        self.emit(Op::Select);
        Ok(())
    }

    fn or(&mut self) -> Parse {
        self.and()?;
        while matches!(
            self.peek().kind,
            TokKind::Kw(Keyword::Or) | TokKind::Punct(Punct::OrOr)
        ) {
            let op = self.advance();
            self.operand_after(op, Self::and)?;
            self.emit(Op::Bin(Bin::Or));
        }
        Ok(())
    }

    fn and(&mut self) -> Parse {
        self.not()?;
        while matches!(
            self.peek().kind,
            TokKind::Kw(Keyword::And) | TokKind::Punct(Punct::AndAnd)
        ) {
            let op = self.advance();
            self.operand_after(op, Self::not)?;
            self.emit(Op::Bin(Bin::And));
        }
        Ok(())
    }

    fn not(&mut self) -> Parse {
        if self.peek().kind != TokKind::Kw(Keyword::Not) {
            return self.compare();
        }
        let op = self.advance();
        self.enter()?;
        let r = self.operand_after(op, Self::not);
        self.depth -= 1;
        r?;
        self.emit(Op::Un(Un::Not));
        Ok(())
    }

    fn compare(&mut self) -> Parse {
        self.sum()?;
        let Some(cmp) = comparison(self.peek().kind) else {
            return Ok(());
        };
        let op = self.advance();
        self.operand_after(op, Self::sum)?;
        self.emit(Op::Bin(cmp));
        let next = self.peek();
        if comparison(next.kind).is_some() {
            return self.fail_with(next.span, |_| {
                "comparisons can't be chained; write 'a < b and b < c'".to_string()
            });
        }
        Ok(())
    }

    fn sum(&mut self) -> Parse {
        self.product()?;
        loop {
            let bin = match self.peek().kind {
                TokKind::Punct(Punct::Plus) => Bin::Add,
                TokKind::Punct(Punct::Minus) => Bin::Sub,
                _ => return Ok(()),
            };
            let op = self.advance();
            self.operand_after(op, Self::product)?;
            self.emit(Op::Bin(bin));
        }
    }

    fn product(&mut self) -> Parse {
        self.unary()?;
        loop {
            let bin = match self.peek().kind {
                TokKind::Punct(Punct::Star) => Bin::Mul,
                TokKind::Punct(Punct::Slash) => Bin::Div,
                TokKind::Punct(Punct::Percent) => Bin::Mod,
                _ => return Ok(()),
            };
            let op = self.advance();
            self.operand_after(op, Self::unary)?;
            self.emit(Op::Bin(bin));
        }
    }

    fn unary(&mut self) -> Parse {
        let un = match self.peek().kind {
            TokKind::Punct(Punct::Minus) => Some(Un::Neg),
            TokKind::Punct(Punct::Bang) => Some(Un::Not),
            TokKind::Punct(Punct::Plus) => None,
            _ => return self.power(),
        };
        let op = self.advance();
        self.enter()?;
        let r = self.operand_after(op, Self::unary);
        self.depth -= 1;
        r?;
        if let Some(un) = un {
            self.emit(Op::Un(un));
        }
        Ok(())
    }

    fn power(&mut self) -> Parse {
        self.atom()?;
        if self.peek().kind != TokKind::Punct(Punct::Caret) {
            return Ok(());
        }
        let op = self.advance();
        self.enter()?;
        let r = self.operand_after(op, Self::unary);
        self.depth -= 1;
        r?;
        self.emit(Op::Bin(Bin::Pow));
        Ok(())
    }

    fn atom(&mut self) -> Parse {
        let t = self.advance();
        match t.kind {
            TokKind::Num(v) => {
                self.emit(Op::Const(v));
                Ok(())
            }
            TokKind::Kw(Keyword::True) => {
                self.emit(Op::Const(1.0));
                Ok(())
            }
            TokKind::Kw(Keyword::False) => {
                self.emit(Op::Const(0.0));
                Ok(())
            }
            TokKind::Kw(Keyword::Fitness) => {
                self.emit(Op::Fitness);
                Ok(())
            }
            TokKind::Name | TokKind::Kw(Keyword::If)
                if self.peek().kind == TokKind::Punct(Punct::LParen) =>
            {
                self.call(t)
            }
            TokKind::Kw(Keyword::If) => self.fail_with(t.span, |_| {
                "'if' as a value needs parentheses: if(condition, a, b)".to_string()
            }),
            TokKind::Name => {
                self.name(t);
                Ok(())
            }
            TokKind::Punct(Punct::LParen) => {
                // `expr` counts this nesting level.
                self.operand_after(t, Self::expr)?;
                let close = self.peek();
                if close.kind == TokKind::Punct(Punct::RParen) {
                    self.advance();
                    return Ok(());
                }
                if close.kind == TokKind::Error {
                    return Err(Stop);
                }
                let (l, col) = (t.span.start.line, t.span.start.column);
                self.fail_with(Self::found_span(close), |c| {
                    format!(
                        "expected ')' to close the '(' at {l}:{col}, found {}",
                        c.describe(close)
                    )
                })
            }
            // A bad number or character where a value belongs: already
            // reported; go on as if it were a value, to find later errors.
            TokKind::Error => Ok(()),
            TokKind::Kw(Keyword::Not) => self.fail_with(t.span, |_| {
                "'not' applies to everything after it, so here it needs parentheses: (not …)"
                    .to_string()
            }),
            _ => self.fail_with(Self::found_span(t), |c| {
                format!("expected an expression, found {}", c.describe(t))
            }),
        }
    }

    /// A function call; `name_tok` is consumed and `(` is next.
    fn call(&mut self, name_tok: Token) -> Parse {
        let name = self.text(name_tok);
        let open = self.advance();
        // Each argument's `expr` counts this nesting level.
        let (count, close) = self.call_args(name, open)?;
        let span = name_tok.span.to(close.span);
        // After an error nothing needs emitting: the code is never run.
        let Some((kind, signature)) = builtins::lookup(name) else {
            self.unknown_function(name_tok);
            return Ok(());
        };
        let (min, max) = kind.arity();
        if count < min || count > max {
            self.arity_error(span, name, signature, count);
            return Ok(());
        }
        match kind {
            FnKind::Un(u) => self.emit(Op::Un(u)),
            FnKind::Bin(b) => self.emit(Op::Bin(b)),
            // Arguments were combined pairwise as they were parsed.
            FnKind::Variadic(_) => {}
            FnKind::Select => self.emit(Op::Select),
            FnKind::Clamp => self.emit(Op::Clamp),
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn unknown_function(&mut self, name_tok: Token) {
        let name = self.text(name_tok);
        let message =
            if self.by_name.contains_key(name) || self.locals.iter().any(|l| l.name == name) {
                format!("'{name}' is a value, not a function; to multiply write '{name} * (…)'")
            } else if let Some(s) = suggest::closest(name, builtins::function_names()) {
                format!("unknown function '{name}'; did you mean '{s}'?")
            } else {
                format!("unknown function '{name}'")
            };
        self.error(name_tok.span, message);
    }

    #[cold]
    #[inline(never)]
    fn arity_error(&mut self, span: Span, name: &str, signature: &str, count: usize) {
        let Some((kind, _)) = builtins::lookup(name) else {
            return;
        };
        let (min, max) = kind.arity();
        let wanted = if max == usize::MAX {
            format!("{min} or more arguments")
        } else {
            plural(min, "argument", "arguments")
        };
        self.error(
            span,
            format!("'{name}' takes {wanted}, as in {signature}, but got {count}"),
        );
    }

    #[cold]
    #[inline(never)]
    fn call_args_error(&mut self, name: &str, found: Token, line: u32, column: u32) -> Stop {
        let message = format!(
            "expected ',' or ')' in the call to '{name}' opened at {line}:{column}, found {}",
            self.describe(found)
        );
        self.error(Self::found_span(found), message);
        Stop
    }

    /// Parses `a, b, …)` after `(`; returns the argument count and the `)`.
    /// Arguments of `min`/`max` are combined as they come, which keeps the
    /// evaluation stack shallow however many there are.
    fn call_args(&mut self, name: &str, open: Token) -> Result<(usize, Token), Stop> {
        let pairwise = match builtins::lookup(name) {
            Some((FnKind::Variadic(b), _)) => Some(b),
            _ => None,
        };
        let mut count = 0usize;
        if self.peek().kind == TokKind::Punct(Punct::RParen) {
            return Ok((0, self.advance()));
        }
        let mut after = open;
        loop {
            self.operand_after(after, Self::expr)?;
            count += 1;
            if count >= 2 {
                if let Some(b) = pairwise {
                    self.emit(Op::Bin(b));
                }
            }
            let t = self.peek();
            match t.kind {
                TokKind::Punct(Punct::Comma) => after = self.advance(),
                TokKind::Punct(Punct::RParen) => {
                    self.advance();
                    return Ok((count, t));
                }
                TokKind::Error => return Err(Stop),
                _ => {
                    let (l, col) = (open.span.start.line, open.span.start.column);
                    return Err(self.call_args_error(name, t, l, col));
                }
            }
        }
    }
}

impl<'s, 'n> Compiler<'s, 'n> {
    // ----- names -----

    /// Resolves a name in expression position and emits its load; unknown
    /// names are reported (with a suggestion) without stopping the parse.
    fn name(&mut self, t: Token) {
        let full = self.text(t);
        let (is_last, base) = match full.strip_prefix("last.") {
            Some(rest) => (true, rest),
            None => (false, full),
        };
        if is_last && (base == "last" || base.starts_with("last.")) {
            self.error(
                t.span,
                "only one frame back is kept: write 'last.NAME', not 'last.last.NAME'",
            );
            return;
        }
        if base == "fitness" {
            self.emit(if is_last {
                Op::LastFitness
            } else {
                Op::Fitness
            });
            return;
        }
        if let Some(slot) = self.locals.iter().position(|l| l.name == base) {
            let slot = slot as u32;
            if is_last {
                self.keeps_last_locals = true;
                self.emit(Op::LastLocal(slot));
            } else {
                self.emit(Op::Local(slot));
            }
            return;
        }
        if let Some(&slot) = self.by_name.get(base) {
            if is_last {
                self.used_last[slot as usize] = true;
                self.emit(Op::Last(slot));
            } else {
                self.used_cur[slot as usize] = true;
                self.emit(Op::Cur(slot));
            }
            return;
        }
        if !is_last {
            if let Some((_, v)) = BUILTIN_CONSTANTS.iter().find(|(c, _)| *c == base) {
                self.emit(Op::Const(*v));
                return;
            }
        }
        if self.diags.len() >= MAX_DIAGNOSTICS {
            return; // Not worth the suggestion search: it would be dropped.
        }
        let message = self.unknown_name_message(full, is_last, base);
        self.error(t.span, message);
    }

    fn unknown_name_message(&self, full: &str, is_last: bool, base: &str) -> String {
        if full == "last" {
            return "'last' needs a name after it, as in 'last.torso.x'".to_string();
        }
        if self.defining == Some(base) {
            return format!(
                "'{base}' is used in its own definition; a local is computed afresh every frame (its previous value, 'last.{base}', can be used after this line)"
            );
        }
        if let Some((_, line)) = self.all_lets.iter().find(|(n, _)| *n == base) {
            return format!(
                "'{base}' is used before its definition on line {line}; move that 'let' above this line"
            );
        }
        if builtins::lookup(base).is_some() {
            return format!("'{base}' is a function; call it like {base}(…)");
        }
        let prefix = if is_last { "last." } else { "" };
        // `torso` when the simulation has `torso.x`, `torso.y`, …
        let with_dot = format!("{base}.");
        let parts: Vec<&str> = self
            .names
            .iter()
            .filter(|n| n.starts_with(&with_dot) && lexer::is_valid_name(n))
            .copied()
            .take(5)
            .collect();
        if !parts.is_empty() {
            let mut list: Vec<String> = parts
                .iter()
                .take(4)
                .map(|p| format!("{prefix}{p}"))
                .collect();
            if parts.len() > 4 {
                list.push("…".to_string());
            }
            return format!(
                "'{full}' is not a value by itself; use one of {}",
                list.join(", ")
            );
        }
        let locals = self.locals.iter().map(|l| l.name.as_str());
        let sim = self
            .names
            .iter()
            .copied()
            .filter(|n| lexer::is_valid_name(n));
        let constants = BUILTIN_CONSTANTS.iter().map(|(c, _)| *c);
        let suggestion = if is_last {
            suggest::closest(base, sim.chain(locals).chain(["fitness"]))
        } else {
            suggest::closest(
                base,
                sim.chain(locals)
                    .chain(["fitness", "true", "false"])
                    .chain(constants),
            )
        };
        match suggestion {
            Some(s) => format!("unknown name '{full}'; did you mean '{prefix}{s}'?"),
            None if KEYWORDS.contains(&base) => format!("'{base}' can't be used after 'last.'"),
            None => format!("unknown name '{full}'"),
        }
    }

    // ----- result -----

    fn finish(mut self) -> Result<Program, Vec<Diagnostic>> {
        // Only when nothing else is wrong: a misspelt `fitness` line already
        // explains itself.
        if !self.saw_fitness_statement && self.diags.is_empty() {
            self.diags.push(Diagnostic::new(
                Span::START,
                "this evaluator never changes 'fitness'; add a line such as 'fitness += torso.x * dt'",
            ));
        }
        if !self.diags.is_empty() {
            let mut diags = self.diags;
            diags.sort_by_key(|d| (d.line, d.column));
            // The lexer reports every bad character; keep the first few.
            diags.truncate(MAX_DIAGNOSTICS);
            return Err(diags);
        }
        let mut depth = 0usize;
        let mut stack_depth = 0usize;
        for op in &self.code {
            let (pops, pushes) = op.stack_effect();
            depth = depth.saturating_sub(pops) + pushes;
            stack_depth = stack_depth.max(depth);
        }
        debug_assert_eq!(depth, 0, "every statement consumes its value");
        let pick = |used: &[bool]| -> Vec<usize> {
            used.iter()
                .enumerate()
                .filter_map(|(i, &u)| u.then_some(i))
                .collect()
        };
        let used_last_names = pick(&self.used_last);
        let used_names: Vec<usize> = self
            .used_cur
            .iter()
            .zip(&self.used_last)
            .enumerate()
            .filter_map(|(i, (&c, &l))| (c || l).then_some(i))
            .collect();
        Ok(Program {
            code: self.code,
            stack_depth,
            local_count: self.locals.len(),
            keeps_last_locals: self.keeps_last_locals,
            used_names,
            used_last_names,
            statement_lines: self.statement_lines,
            can_end_early: self.can_end_early,
        })
    }
}
