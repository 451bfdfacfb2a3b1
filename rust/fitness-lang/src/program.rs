//! Compiled programs and their per-frame evaluation.
//!
//! A [`Program`] is flat postfix bytecode over an `f64` stack whose maximum
//! depth is computed at compile time, so [`Program::step`] allocates nothing
//! and does a bounded amount of work: one pass over at most
//! [`crate::limits::MAX_INSTRUCTIONS`] instructions, no loops, no jumps.
//!
//! Non-finite values (NaN, ±infinity) never stop evaluation. They may flow
//! through expressions and locals freely; they are caught where they would
//! matter:
//! - a `fitness +=`, `-=` or `=` whose new fitness would not be finite is
//!   skipped, so the fitness total is always a finite number;
//! - an `end if` whose condition is NaN does not end the episode.
//!
//! Each such event increments [`ProgramState::non_finite_count`] and the first
//! one is remembered ([`ProgramState::first_non_finite`]) so the simulation
//! can flag the creature and the editor can point at the line.

use crate::builtins::{self, Bin, Un};

/// One bytecode instruction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Op {
    /// Push a constant.
    Const(f64),
    /// Push simulation slot `i` of this frame.
    Cur(u32),
    /// Push simulation slot `i` of the previous frame.
    Last(u32),
    /// Push local `i`.
    Local(u32),
    /// Push local `i` as it was at the end of the previous frame.
    LastLocal(u32),
    /// Push the running fitness.
    Fitness,
    /// Push the fitness at the start of this frame.
    LastFitness,
    Un(Un),
    Bin(Bin),
    /// `Bin` whose right operand is a constant, fused to save a dispatch
    /// (as are the three below, with a slot, previous slot or local).
    BinConst(Bin, f64),
    BinCur(Bin, u32),
    BinLast(Bin, u32),
    BinLocal(Bin, u32),
    /// Pop `b`, `a`, `c`; push `if(c, a, b)`.
    Select,
    /// Pop `high`, `low`, `x`; push `clamp(x, low, high)`.
    Clamp,
    /// Pop into local `i`.
    Store(u32),
    /// Pop and add to fitness (statement index for error reports).
    FitnessAdd(u32),
    /// Pop and subtract from fitness.
    FitnessSub(u32),
    /// Pop and set fitness.
    FitnessSet(u32),
    /// Pop a condition; if true, stop this frame and request the end.
    EndIf(u32),
}

impl Op {
    /// (values popped, values pushed).
    pub(crate) fn stack_effect(self) -> (usize, usize) {
        match self {
            Op::Const(_)
            | Op::Cur(_)
            | Op::Last(_)
            | Op::Local(_)
            | Op::LastLocal(_)
            | Op::Fitness
            | Op::LastFitness => (0, 1),
            Op::Un(_) | Op::BinConst(..) | Op::BinCur(..) | Op::BinLast(..) | Op::BinLocal(..) => {
                (1, 1)
            }
            Op::Bin(_) => (2, 1),
            Op::Select | Op::Clamp => (3, 1),
            Op::Store(_)
            | Op::FitnessAdd(_)
            | Op::FitnessSub(_)
            | Op::FitnessSet(_)
            | Op::EndIf(_) => (1, 0),
        }
    }
}

/// A compiled evaluator, ready to run every frame.
///
/// Immutable after compilation and `Clone + Send + Sync`, so one program can
/// be shared by every worker thread; all per-creature data lives in a
/// [`ProgramState`].
#[derive(Debug, Clone, PartialEq)]
pub struct Program {
    pub(crate) code: Vec<Op>,
    pub(crate) stack_depth: usize,
    pub(crate) local_count: usize,
    pub(crate) keeps_last_locals: bool,
    pub(crate) used_names: Vec<usize>,
    pub(crate) used_last_names: Vec<usize>,
    pub(crate) statement_lines: Vec<u32>,
    pub(crate) can_end_early: bool,
}

/// What one frame's evaluation asks of the simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StepOutcome {
    /// An `end if` condition was true: the episode should stop after this
    /// frame. Statements after that `end if` did not run this frame.
    pub end_requested: bool,
}

/// Where and when a non-finite value was first caught.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NonFiniteEvent {
    /// 1-based source line of the statement that caught it.
    pub line: u32,
    /// 0-based frame (number of earlier `step` calls since the last reset).
    pub frame: u64,
}

/// The per-creature, per-episode data of a running program: fitness, locals,
/// previous-frame values and the scratch stack. Create it with
/// [`Program::new_state`] (which sizes it once) and [`ProgramState::reset`]
/// it between episodes; stepping never allocates.
#[derive(Debug, Clone, PartialEq)]
pub struct ProgramState {
    fitness: f64,
    frame: u64,
    non_finite: u32,
    first_non_finite: Option<NonFiniteEvent>,
    locals: Vec<f64>,
    last_locals: Vec<f64>,
    stack: Vec<f64>,
}

impl ProgramState {
    /// The fitness accumulated so far; always finite, 0 before the first frame.
    pub fn fitness(&self) -> f64 {
        self.fitness
    }

    /// How many times a non-finite value was caught (a skipped fitness update
    /// or a NaN `end if` condition); saturates at `u32::MAX`.
    pub fn non_finite_count(&self) -> u32 {
        self.non_finite
    }

    /// The first non-finite event since the last reset, if any.
    pub fn first_non_finite(&self) -> Option<NonFiniteEvent> {
        self.first_non_finite
    }

    /// How many frames were evaluated since the last reset.
    pub fn frames(&self) -> u64 {
        self.frame
    }

    /// Starts a new episode: fitness 0, no frames, no events, locals 0.
    pub fn reset(&mut self) {
        self.fitness = 0.0;
        self.frame = 0;
        self.non_finite = 0;
        self.first_non_finite = None;
        self.locals.fill(0.0);
        self.last_locals.fill(0.0);
    }
}

impl Program {
    /// Whether the program reads any `last.NAME` of a simulation value, i.e.
    /// whether the simulation must keep the previous frame's slots.
    pub fn uses_last(&self) -> bool {
        !self.used_last_names.is_empty()
    }

    /// Slot indices (into the `names` given to [`crate::compile`]) the
    /// program reads, current or `last.`, sorted and without duplicates, so
    /// the simulation can skip computing the others.
    pub fn used_names(&self) -> &[usize] {
        &self.used_names
    }

    /// Slot indices read through `last.`, sorted and without duplicates (a
    /// subset of [`Program::used_names`]).
    pub fn used_last_names(&self) -> &[usize] {
        &self.used_last_names
    }

    /// Whether the program has an `end if`, i.e. may end an episode early.
    pub fn can_end_early(&self) -> bool {
        self.can_end_early
    }

    /// Number of bytecode instructions run per frame (after constant
    /// folding); a measure of the evaluation cost.
    pub fn instruction_count(&self) -> usize {
        self.code.len()
    }

    /// A fresh state for one creature's episode, sized for this program.
    pub fn new_state(&self) -> ProgramState {
        ProgramState {
            fitness: 0.0,
            frame: 0,
            non_finite: 0,
            first_non_finite: None,
            locals: vec![0.0; self.local_count],
            last_locals: vec![0.0; self.local_count],
            stack: vec![0.0; self.stack_depth],
        }
    }

    fn line_of(&self, statement: u32) -> u32 {
        self.statement_lines
            .get(statement as usize)
            .copied()
            .unwrap_or(0)
    }

    /// Evaluates one frame: runs the statements top to bottom, updating the
    /// fitness and locals in `state`.
    ///
    /// `cur` and `last` are slot arrays indexed like the `names` given to
    /// [`crate::compile`]: this frame's values and the previous frame's. On
    /// the first frame after a reset `last` is ignored and `cur` is used
    /// instead ("last = current"), so the simulation may pass anything there.
    /// A slot missing from a short array reads as NaN (and is then caught as
    /// a non-finite value). A state made by another program is resized on
    /// first use (the only case where this allocates).
    pub fn step(&self, cur: &[f64], last: &[f64], state: &mut ProgramState) -> StepOutcome {
        if state.stack.len() < self.stack_depth || state.locals.len() < self.local_count {
            state.stack.resize(self.stack_depth, 0.0);
            state.locals.resize(self.local_count, 0.0);
            state.last_locals.resize(self.local_count, 0.0);
        }
        let first_frame = state.frame == 0;
        let last = if first_frame { cur } else { last };
        let frame_start_fitness = state.fitness;
        let mut fitness = state.fitness;
        let mut caught: Option<u32> = None;
        let mut caught_count = 0u32;
        let mut outcome = StepOutcome::default();
        // Split borrows so the loop works on plain slices.
        let stack = &mut state.stack[..self.stack_depth];
        let locals = &mut state.locals[..];
        let last_locals = &mut state.last_locals[..];
        let mut sp = 0usize;
        for op in &self.code {
            match *op {
                Op::Const(v) => {
                    stack[sp] = v;
                    sp += 1;
                }
                Op::Cur(i) => {
                    stack[sp] = cur.get(i as usize).copied().unwrap_or(f64::NAN);
                    sp += 1;
                }
                Op::Last(i) => {
                    stack[sp] = last.get(i as usize).copied().unwrap_or(f64::NAN);
                    sp += 1;
                }
                Op::Local(i) => {
                    stack[sp] = locals[i as usize];
                    sp += 1;
                }
                Op::LastLocal(i) => {
                    stack[sp] = last_locals[i as usize];
                    sp += 1;
                }
                Op::Fitness => {
                    stack[sp] = fitness;
                    sp += 1;
                }
                Op::LastFitness => {
                    stack[sp] = frame_start_fitness;
                    sp += 1;
                }
                Op::Un(u) => {
                    stack[sp - 1] = builtins::un(u, stack[sp - 1]);
                }
                Op::Bin(b) => {
                    sp -= 1;
                    stack[sp - 1] = builtins::bin(b, stack[sp - 1], stack[sp]);
                }
                Op::BinConst(b, v) => {
                    stack[sp - 1] = builtins::bin(b, stack[sp - 1], v);
                }
                Op::BinCur(b, i) => {
                    let v = cur.get(i as usize).copied().unwrap_or(f64::NAN);
                    stack[sp - 1] = builtins::bin(b, stack[sp - 1], v);
                }
                Op::BinLast(b, i) => {
                    let v = last.get(i as usize).copied().unwrap_or(f64::NAN);
                    stack[sp - 1] = builtins::bin(b, stack[sp - 1], v);
                }
                Op::BinLocal(b, i) => {
                    stack[sp - 1] = builtins::bin(b, stack[sp - 1], locals[i as usize]);
                }
                Op::Select => {
                    sp -= 2;
                    stack[sp - 1] = builtins::select(stack[sp - 1], stack[sp], stack[sp + 1]);
                }
                Op::Clamp => {
                    sp -= 2;
                    stack[sp - 1] = builtins::clamp(stack[sp - 1], stack[sp], stack[sp + 1]);
                }
                Op::Store(i) => {
                    sp -= 1;
                    locals[i as usize] = stack[sp];
                    if first_frame {
                        // On the first frame `last.x` of a local is its
                        // current value, like `last.` of simulation values.
                        last_locals[i as usize] = stack[sp];
                    }
                }
                Op::FitnessAdd(s) | Op::FitnessSub(s) | Op::FitnessSet(s) => {
                    sp -= 1;
                    let v = stack[sp];
                    let new = match *op {
                        Op::FitnessAdd(_) => fitness + v,
                        Op::FitnessSub(_) => fitness - v,
                        _ => v,
                    };
                    if new.is_finite() {
                        fitness = new;
                    } else {
                        caught_count += 1;
                        caught.get_or_insert(s);
                    }
                }
                Op::EndIf(s) => {
                    sp -= 1;
                    let c = stack[sp];
                    if c.is_nan() {
                        caught_count += 1;
                        caught.get_or_insert(s);
                    } else if c != 0.0 {
                        outcome.end_requested = true;
                        break;
                    }
                }
            }
        }
        state.fitness = fitness;
        if caught_count > 0 {
            state.non_finite = state.non_finite.saturating_add(caught_count);
            if state.first_non_finite.is_none() {
                if let Some(s) = caught {
                    state.first_non_finite = Some(NonFiniteEvent {
                        line: self.line_of(s),
                        frame: state.frame,
                    });
                }
            }
        }
        if self.keeps_last_locals {
            state.last_locals.copy_from_slice(&state.locals);
        }
        state.frame += 1;
        outcome
    }
}
