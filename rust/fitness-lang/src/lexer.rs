//! The lexer: evaluator text to tokens with line:column spans.
//!
//! Names are dotted (`knee_l.angle_x`, `last.torso.x`) and lexed as one
//! token so that resolution can see the whole name. Newlines are tokens
//! because they end statements. Problems (a stray `@`, a malformed number)
//! become diagnostics plus an [`TokKind::Error`] token, so the parser can
//! skip the affected statement without reporting a second, confusing error.

use crate::diagnostic::{Diagnostic, Pos, Span};
use crate::limits::MAX_NAME_CHARS;

/// Punctuation and operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Punct {
    Plus,
    Minus,
    Star,
    Slash,
    Percent,
    Caret,
    LParen,
    RParen,
    Comma,
    Question,
    Colon,
    Lt,
    Le,
    Gt,
    Ge,
    EqEq,
    Ne,
    Assign,
    PlusAssign,
    MinusAssign,
    /// `!`, an alias of `not`.
    Bang,
    /// `&&`, an alias of `and`.
    AndAnd,
    /// `||`, an alias of `or`.
    OrOr,
}

impl Punct {
    /// The operator as typed, for messages.
    pub fn text(self) -> &'static str {
        match self {
            Punct::Plus => "+",
            Punct::Minus => "-",
            Punct::Star => "*",
            Punct::Slash => "/",
            Punct::Percent => "%",
            Punct::Caret => "^",
            Punct::LParen => "(",
            Punct::RParen => ")",
            Punct::Comma => ",",
            Punct::Question => "?",
            Punct::Colon => ":",
            Punct::Lt => "<",
            Punct::Le => "<=",
            Punct::Gt => ">",
            Punct::Ge => ">=",
            Punct::EqEq => "==",
            Punct::Ne => "!=",
            Punct::Assign => "=",
            Punct::PlusAssign => "+=",
            Punct::MinusAssign => "-=",
            Punct::Bang => "!",
            Punct::AndAnd => "&&",
            Punct::OrOr => "||",
        }
    }
}

/// Reserved words. They cannot be simulation names or local names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Keyword {
    Fitness,
    Let,
    End,
    If,
    When,
    And,
    Or,
    Not,
    True,
    False,
}

impl Keyword {
    fn from_word(word: &str) -> Option<Keyword> {
        Some(match word {
            "fitness" => Keyword::Fitness,
            "let" => Keyword::Let,
            "end" => Keyword::End,
            "if" => Keyword::If,
            "when" => Keyword::When,
            "and" => Keyword::And,
            "or" => Keyword::Or,
            "not" => Keyword::Not,
            "true" => Keyword::True,
            "false" => Keyword::False,
            _ => return None,
        })
    }

    /// The keyword as typed.
    pub fn text(self) -> &'static str {
        match self {
            Keyword::Fitness => "fitness",
            Keyword::Let => "let",
            Keyword::End => "end",
            Keyword::If => "if",
            Keyword::When => "when",
            Keyword::And => "and",
            Keyword::Or => "or",
            Keyword::Not => "not",
            Keyword::True => "true",
            Keyword::False => "false",
        }
    }
}

/// Every reserved word, for checks on local names.
pub(crate) const KEYWORDS: [&str; 10] = [
    "fitness", "let", "end", "if", "when", "and", "or", "not", "true", "false",
];

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum TokKind {
    /// A finite number literal.
    Num(f64),
    /// A (possibly dotted) name; its text is `source[start..end]`.
    Name,
    Kw(Keyword),
    Punct(Punct),
    /// `;` or a line break: the end of a statement.
    Newline,
    Semicolon,
    /// Text the lexer already reported; the parser skips its statement.
    Error,
    /// The end of the source.
    Eof,
}

/// A token with its byte range (for its text) and its line:column span.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Token {
    pub kind: TokKind,
    pub start: usize,
    pub end: usize,
    pub span: Span,
}

/// Walks the source by `char`, tracking byte offset, line and column.
#[derive(Clone)]
struct Cursor<'a> {
    src: &'a str,
    byte: usize,
    line: u32,
    column: u32,
}

impl<'a> Cursor<'a> {
    fn peek(&self) -> Option<char> {
        self.src[self.byte..].chars().next()
    }

    fn peek2(&self) -> Option<char> {
        let mut it = self.src[self.byte..].chars();
        it.next();
        it.next()
    }

    fn pos(&self) -> Pos {
        Pos {
            line: self.line,
            column: self.column,
        }
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.byte += c.len_utf8();
        if c == '\n' {
            self.line += 1;
            self.column = 1;
        } else {
            self.column += 1;
        }
        Some(c)
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.bump();
            true
        } else {
            false
        }
    }

    fn eat_digits(&mut self) -> usize {
        let mut n = 0;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.bump();
            n += 1;
        }
        n
    }
}

fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_'
}

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Whether `name` can be written in an evaluator: ASCII letters, digits and
/// `_` in segments joined by `.`, each segment starting with a letter or `_`,
/// at most [`MAX_NAME_CHARS`] long. The simulation should only offer such
/// names; others can never be referenced.
pub fn is_valid_name(name: &str) -> bool {
    name.len() <= MAX_NAME_CHARS
        && name.split('.').all(|seg| {
            let mut chars = seg.chars();
            chars.next().is_some_and(is_name_start) && chars.all(is_name_char)
        })
}

/// Splits `src` into tokens, appending problems to `diags`. Always ends with
/// an `Eof` token.
pub(crate) fn lex(src: &str, diags: &mut Vec<Diagnostic>) -> Vec<Token> {
    let mut cur = Cursor {
        src,
        byte: 0,
        line: 1,
        column: 1,
    };
    let mut toks = Vec::new();
    loop {
        let start_byte = cur.byte;
        let start = cur.pos();
        let Some(c) = cur.bump() else {
            toks.push(Token {
                kind: TokKind::Eof,
                start: start_byte,
                end: start_byte,
                span: Span { start, end: start },
            });
            return toks;
        };
        let kind = match c {
            '\n' => {
                // A line break marks the end of its own line.
                toks.push(Token {
                    kind: TokKind::Newline,
                    start: start_byte,
                    end: cur.byte,
                    span: Span { start, end: start },
                });
                continue;
            }
            ' ' | '\t' | '\r' => continue,
            '#' => {
                while cur.peek().is_some_and(|c| c != '\n') {
                    cur.bump();
                }
                continue;
            }
            ';' => TokKind::Semicolon,
            '0'..='9' | '.' if c != '.' || cur.peek().is_some_and(|d| d.is_ascii_digit()) => {
                lex_number(&mut cur, c, start_byte, start, diags)
            }
            c if is_name_start(c) => lex_name(&mut cur, start_byte, start, diags),
            '+' => punct_eq(&mut cur, Punct::Plus, Punct::PlusAssign),
            '-' => punct_eq(&mut cur, Punct::Minus, Punct::MinusAssign),
            '*' => TokKind::Punct(Punct::Star),
            '/' => TokKind::Punct(Punct::Slash),
            '%' => TokKind::Punct(Punct::Percent),
            '^' => TokKind::Punct(Punct::Caret),
            '(' => TokKind::Punct(Punct::LParen),
            ')' => TokKind::Punct(Punct::RParen),
            ',' => TokKind::Punct(Punct::Comma),
            '?' => TokKind::Punct(Punct::Question),
            ':' => TokKind::Punct(Punct::Colon),
            '<' => punct_eq(&mut cur, Punct::Lt, Punct::Le),
            '>' => punct_eq(&mut cur, Punct::Gt, Punct::Ge),
            '=' => punct_eq(&mut cur, Punct::Assign, Punct::EqEq),
            '!' => punct_eq(&mut cur, Punct::Bang, Punct::Ne),
            '&' if cur.eat('&') => TokKind::Punct(Punct::AndAnd),
            '|' if cur.eat('|') => TokKind::Punct(Punct::OrOr),
            other => {
                let span = Span {
                    start,
                    end: cur.pos(),
                };
                let hint = match other {
                    '&' => "; for 'and' write 'and' or '&&'",
                    '|' => "; for 'or' write 'or' or '||'",
                    '"' | '\'' => "; the language has numbers only, no text",
                    '[' | ']' | '{' | '}' => "; group with '(' and ')'",
                    '.' => "; names are written like 'torso.x'",
                    _ => "",
                };
                diags.push(Diagnostic::new(
                    span,
                    format!("unexpected character '{}'{hint}", other.escape_debug()),
                ));
                TokKind::Error
            }
        };
        toks.push(Token {
            kind,
            start: start_byte,
            end: cur.byte,
            span: Span {
                start,
                end: cur.pos(),
            },
        });
    }
}

/// `plain`, or `with_eq` if an `=` follows.
fn punct_eq(cur: &mut Cursor<'_>, plain: Punct, with_eq: Punct) -> TokKind {
    if cur.eat('=') {
        TokKind::Punct(with_eq)
    } else {
        TokKind::Punct(plain)
    }
}

/// Lexes `12`, `0.5`, `.5`, `1.`, `1e-3`; the first char is already consumed.
fn lex_number(
    cur: &mut Cursor<'_>,
    first: char,
    start_byte: usize,
    start: Pos,
    diags: &mut Vec<Diagnostic>,
) -> TokKind {
    let mut problem: Option<String> = None;
    if first != '.' {
        cur.eat_digits();
        if cur.peek() == Some('.') && cur.peek2().is_none_or(|c| !is_name_start(c)) {
            cur.bump();
            cur.eat_digits();
        }
    } else {
        cur.eat_digits();
    }
    if matches!(cur.peek(), Some('e' | 'E')) {
        let before_exponent = cur.clone();
        cur.bump();
        if matches!(cur.peek(), Some('+' | '-')) {
            cur.bump();
        }
        if cur.eat_digits() == 0 {
            // Not an exponent after all: the `e` is a glued letter, below.
            *cur = before_exponent;
        }
    }
    // A letter glued to a number: `2x`, `3torso.x`, `1e`.
    let number_end = cur.byte;
    if cur.peek().is_some_and(is_name_char) {
        while cur.peek().is_some_and(|c| is_name_char(c) || c == '.') {
            cur.bump();
        }
        let number = &cur.src[start_byte..number_end];
        let rest = &cur.src[number_end..cur.byte];
        problem = Some(if rest.eq_ignore_ascii_case("e") {
            "an exponent needs digits, as in 1e-3".to_string()
        } else if is_valid_name(rest) {
            format!("a number can't be followed directly by a letter; did you mean '{number} * {rest}'?")
        } else {
            "a number can't be followed directly by a letter".to_string()
        });
    }
    let text = &cur.src[start_byte..cur.byte];
    let span = Span {
        start,
        end: cur.pos(),
    };
    if let Some(why) = problem {
        diags.push(Diagnostic::new(
            span,
            format!("'{text}' is not a valid number: {why}"),
        ));
        return TokKind::Error;
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => TokKind::Num(v),
        Ok(_) => {
            diags.push(Diagnostic::new(
                span,
                format!("the number '{text}' is too large"),
            ));
            TokKind::Error
        }
        Err(_) => {
            diags.push(Diagnostic::new(
                span,
                format!("'{text}' is not a valid number"),
            ));
            TokKind::Error
        }
    }
}

/// Lexes a dotted name or keyword; the first char is already consumed.
fn lex_name(
    cur: &mut Cursor<'_>,
    start_byte: usize,
    start: Pos,
    diags: &mut Vec<Diagnostic>,
) -> TokKind {
    loop {
        while cur.peek().is_some_and(is_name_char) {
            cur.bump();
        }
        if cur.peek() == Some('.') && cur.peek2().is_some_and(is_name_start) {
            cur.bump();
        } else {
            break;
        }
    }
    let text = &cur.src[start_byte..cur.byte];
    let span = Span {
        start,
        end: cur.pos(),
    };
    if text.len() > MAX_NAME_CHARS {
        diags.push(Diagnostic::new(
            span,
            format!(
                "this name is {} characters long; the limit is {MAX_NAME_CHARS}",
                text.len()
            ),
        ));
        return TokKind::Error;
    }
    match Keyword::from_word(text) {
        Some(kw) => TokKind::Kw(kw),
        None => TokKind::Name,
    }
}
