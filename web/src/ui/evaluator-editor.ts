/**
 * The evaluator editor (CodeMirror 6): where people write the fitness
 * expression that scores every creature each frame. The text is checked by
 * the Rust compiler in a worker as they type (debounced), and problems are
 * marked in place with their message (@codemirror/lint); the page is told
 * the outcome of every check so it can hand a valid text to the environment.
 * Highlighting follows fitness-lang's tokens (keywords, numbers, dotted
 * names, `#` comments); completion offers the task's names, the built-in
 * functions and the keywords.
 */
import { autocompletion, closeBrackets, type Completion, type CompletionContext } from '@codemirror/autocomplete';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import {
  bracketMatching,
  HighlightStyle,
  StreamLanguage,
  syntaxHighlighting,
  type StringStream,
} from '@codemirror/language';
import { linter, lintGutter, type Diagnostic } from '@codemirror/lint';
import { EditorState } from '@codemirror/state';
import { drawSelection, EditorView, highlightActiveLine, keymap, lineNumbers, placeholder } from '@codemirror/view';
import { tags } from '@lezer/highlight';
import { diagnosticOffsets, lineStarts } from './diagnostics';
import type { EvaluatorDiagnostic } from '../protocol/views';

/** Quiet time after a keystroke before the text is checked (ms). */
export const CHECK_DELAY_MS = 250;

/** fitness-lang's reserved words (rust/fitness-lang/src/lexer.rs). */
const KEYWORDS = new Set(['fitness', 'let', 'end', 'if', 'when', 'and', 'or', 'not', 'true', 'false']);

/** A tokenizer for highlighting only; the Rust compiler is the judge of validity. */
const fitnessLanguage = StreamLanguage.define<{ afterDot: boolean }>({
  name: 'fitness-lang',
  startState: () => ({ afterDot: false }),
  token(stream: StringStream): string | null {
    if (stream.eatSpace()) return null;
    if (stream.peek() === '#') {
      stream.skipToEnd();
      return 'comment';
    }
    if (stream.match(/^\d+(\.\d*)?([eE][+-]?\d+)?/) || stream.match(/^\.\d+([eE][+-]?\d+)?/)) return 'number';
    const word = stream.match(/^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*/) as RegExpMatchArray | null;
    if (word) {
      const text = word[0];
      if (KEYWORDS.has(text)) return text === 'true' || text === 'false' ? 'bool' : 'keyword';
      if (stream.peek() === '(') return 'function';
      return text.startsWith('last.') ? 'special' : 'variableName';
    }
    if (stream.match(/^(\+=|-=|==|!=|<=|>=|&&|\|\||[-+*/%^<>=!?:])/)) return 'operator';
    if (stream.match(/^[(),]/)) return 'punctuation';
    stream.next();
    return 'invalid';
  },
  languageData: { commentTokens: { line: '#' } },
  tokenTable: { function: tags.function(tags.variableName), special: tags.special(tags.variableName) },
});

const highlight = HighlightStyle.define([
  { tag: tags.keyword, color: '#f0a04b', fontWeight: '600' },
  { tag: tags.bool, color: '#d19af0' },
  { tag: tags.number, color: '#8fd18f' },
  { tag: tags.comment, color: '#6f7890', fontStyle: 'italic' },
  { tag: tags.function(tags.variableName), color: '#7fc4f5' },
  { tag: tags.special(tags.variableName), color: '#e6c07b' },
  { tag: tags.variableName, color: '#e6e9ef' },
  { tag: tags.operator, color: '#c3cad9' },
  { tag: tags.invalid, color: '#f06b6b', textDecoration: 'underline wavy' },
]);

const theme = EditorView.theme(
  {
    '&': {
      backgroundColor: 'var(--bg-inset)',
      color: 'var(--text)',
      fontSize: '13px',
      border: '1px solid var(--border)',
      borderRadius: '8px',
    },
    '&.cm-focused': { outline: '2px solid var(--accent-2)', outlineOffset: '1px' },
    '.cm-content': { fontFamily: 'var(--mono)', caretColor: 'var(--accent)', padding: '6px 0' },
    '.cm-gutters': { backgroundColor: 'transparent', color: 'var(--text-dim)', border: 'none' },
    '.cm-activeLine': { backgroundColor: 'rgba(255,255,255,0.035)' },
    '.cm-activeLineGutter': { backgroundColor: 'transparent', color: 'var(--text)' },
    '.cm-selectionBackground, &.cm-focused .cm-selectionBackground, ::selection': {
      backgroundColor: 'rgba(75,159,240,0.3) !important',
    },
    '.cm-tooltip': { backgroundColor: 'var(--bg-raised)', border: '1px solid var(--border)', color: 'var(--text)' },
    '.cm-tooltip-autocomplete ul li[aria-selected]': { backgroundColor: 'rgba(240,160,75,0.25)', color: 'var(--text)' },
    '.cm-diagnostic-error': { borderLeftColor: 'var(--bad)' },
    '.cm-scroller': { minHeight: '88px', maxHeight: '220px' },
  },
  { dark: true },
);

/** What the editor reports after each check of the text. */
export interface CheckOutcome {
  source: string;
  diagnostics: EvaluatorDiagnostic[];
}

/** How the editor checks text and where it reports. */
export interface EvaluatorEditorOptions {
  initial: string;
  check: (source: string) => Promise<EvaluatorDiagnostic[]>;
  onChecked: (outcome: CheckOutcome) => void;
  /** Called on every edit, before the check (the page marks the text as pending). */
  onEdit?: (source: string) => void;
}

export class EvaluatorEditor {
  readonly view: EditorView;
  private names: Completion[] = [];
  private functions: Completion[] = [];

  constructor(
    parent: HTMLElement,
    private readonly options: EvaluatorEditorOptions,
  ) {
    const keywords: Completion[] = [...KEYWORDS].map((k) => ({ label: k, type: 'keyword' }));
    const complete = (ctx: CompletionContext) => {
      const word = ctx.matchBefore(/[A-Za-z_][A-Za-z0-9_.]*/);
      if (!word || (word.from === word.to && !ctx.explicit)) return null;
      return {
        from: word.from,
        options: [...this.names, ...this.functions, ...keywords],
        validFor: /^[A-Za-z0-9_.]*$/,
      };
    };
    this.view = new EditorView({
      parent,
      state: EditorState.create({
        doc: options.initial,
        extensions: [
          lineNumbers(),
          history(),
          drawSelection(),
          highlightActiveLine(),
          bracketMatching(),
          closeBrackets(),
          fitnessLanguage,
          syntaxHighlighting(highlight),
          autocompletion({ override: [complete], icons: false }),
          lintGutter(),
          linter((view) => this.lint(view), { delay: CHECK_DELAY_MS }),
          keymap.of([...defaultKeymap, ...historyKeymap, indentWithTab]),
          placeholder('fitness += body.y * time'),
          EditorView.lineWrapping,
          EditorView.contentAttributes.of({
            'aria-label': 'Evaluator (fitness expression)',
            'data-testid': 'evaluator-input',
          }),
          EditorView.updateListener.of((u) => {
            if (u.docChanged) options.onEdit?.(u.state.doc.toString());
          }),
          theme,
        ],
      }),
    });
  }

  private async lint(view: EditorView): Promise<Diagnostic[]> {
    const source = view.state.doc.toString();
    let found: EvaluatorDiagnostic[];
    try {
      found = await this.options.check(source);
    } catch (err) {
      // The checker itself failed (it restarts on the next check): say so in place.
      return [
        {
          from: 0,
          to: 0,
          severity: 'warning',
          message: `The evaluator could not be checked: ${err instanceof Error ? err.message : String(err)}`,
        },
      ];
    }
    this.options.onChecked({ source, diagnostics: found });
    const starts = lineStarts(source);
    return found.map((d) => {
      const { from, to } = diagnosticOffsets(source, d, starts);
      return { from, to, severity: 'error', message: `${d.line}:${d.column} ${d.message}`, source: 'fitness-lang' };
    });
  }

  /** The task's names (slots) for completion. */
  setNames(names: readonly string[]): void {
    this.names = names.slice(0, 5_000).map((n) => ({ label: n, type: 'variable' }));
  }

  /** The built-in functions for completion. */
  setFunctions(functions: ReadonlyArray<{ name: string; help: string }>): void {
    this.functions = functions.map((f) => ({ label: f.name, type: 'function', detail: f.help, apply: `${f.name}(` }));
  }

  get text(): string {
    return this.view.state.doc.toString();
  }

  /** Replaces the whole text (a new task, or "restore the task's evaluator"). */
  setText(text: string): void {
    this.view.dispatch({ changes: { from: 0, to: this.view.state.doc.length, insert: text } });
  }

  destroy(): void {
    this.view.destroy();
  }
}
