/**
 * The XOR proof page: evolves XOR networks in a Web Worker through the WASM
 * NEAT engine and shows generation, fitness, species, the best network as a
 * diagram, its truth table and the fitness curve. It is the smallest end to
 * end check of the stack (Rust → WASM → module worker → page).
 */
import type { PageDefinition } from '../ui/page';
import { h, setChildren, statTile } from '../ui/dom';
import { FitnessChart } from '../ui/charts';
import { formatCount, formatFitness, formatOutput, formatRate } from '../ui/format';
import { renderNetworkDiagram } from '../ui/network-diagram';
import { MAX_GENERATIONS_LIMIT, type WorkerToMain, type XorProgress, type XorRunSettings } from '../protocol/xor';
import { XorWorkerClient } from './xor-client';
import { isCaseRight, XOR_CASES, XOR_MAX_FITNESS } from './xor-task';
import { parseXorSettings, type SettingsInput } from './xor-settings';

/** What the run is doing, as the page shows it. */
type RunState = 'loading' | 'idle' | 'running' | 'paused' | 'solved' | 'limit' | 'failed';

const STATE_TEXT: Record<RunState, string> = {
  loading: 'Loading WASM…',
  idle: 'Ready',
  running: 'Evolving',
  paused: 'Paused',
  solved: 'Solved',
  limit: 'Not solved within the generation limit',
  failed: 'Stopped by an error',
};

/** Diagram drawing size in SVG units (it scales to the card's width). */
const DIAGRAM_W = 560;
const DIAGRAM_H = 300;

function field(label: string, input: HTMLElement, hint?: string): HTMLElement {
  return h(
    'label',
    { class: 'field' },
    h('span', { class: 'field-label' }, label),
    input,
    hint ? h('span', { class: 'field-hint' }, hint) : null,
  );
}

function mount(container: HTMLElement): () => void {
  let state: RunState = 'loading';
  let workerReady = false;
  /** Counts Start clicks; on the status pill as data-run, so tests can tell runs apart. */
  let runNumber = 0;

  // ---- controls
  const seedInput = h('input', {
    testid: 'xor-seed',
    attrs: { type: 'number', min: '0', max: '4294967295', step: '1', value: '1', inputmode: 'numeric' },
  });
  const maxGenInput = h('input', {
    testid: 'xor-max-generations',
    attrs: {
      type: 'number',
      min: '1',
      max: String(MAX_GENERATIONS_LIMIT),
      step: '1',
      value: '300',
      inputmode: 'numeric',
    },
  });
  const configInput = h('textarea', {
    testid: 'xor-config',
    attrs: { rows: '6', spellcheck: 'false', 'aria-label': 'NEAT config overrides (JSON)' },
  });
  const settingsError = h('p', { class: 'field-error', testid: 'xor-settings-error', hidden: true });
  const primary = h('button', { class: 'btn btn-primary', testid: 'xor-start', attrs: { type: 'button' } }, 'Start');
  const reset = h('button', { class: 'btn', testid: 'xor-reset', attrs: { type: 'button' } }, 'Reset');

  // ---- status and stats
  const statePill = h('span', { class: 'pill', testid: 'xor-status' }, STATE_TEXT.loading);
  const solvedNote = h('span', { class: 'solved-note', testid: 'xor-solved', hidden: true });
  const gen = statTile('Generation', 'xor-generation');
  const best = statTile('Best fitness', 'xor-best', `of ${XOR_MAX_FITNESS}`);
  const species = statTile('Species', 'xor-species');
  const popSize = statTile('Population', 'xor-population');
  const speed = statTile('Speed', 'xor-speed');

  // ---- error banner
  const errorTitle = h('strong', {});
  const errorText = h('pre', { class: 'error-text', testid: 'error-message' });
  const errorBanner = h(
    'div',
    { class: 'error-banner', testid: 'error-banner', hidden: true, attrs: { role: 'alert' } },
    h('div', { class: 'error-body' }, errorTitle, errorText),
    h(
      'button',
      { class: 'btn btn-small', attrs: { type: 'button' }, on: { click: () => (errorBanner.hidden = true) } },
      'Dismiss',
    ),
  );

  // ---- results
  const diagramHolder = h(
    'div',
    { class: 'diagram', testid: 'xor-network' },
    h('p', { class: 'placeholder' }, 'The best network appears here once evolution starts.'),
  );
  const diagramCaption = h('p', { class: 'caption', testid: 'xor-network-caption' });
  const truthBody = h('tbody', {});
  const chartHolder = h('div', { class: 'chart' });

  const view = h(
    'section',
    { class: 'page page-xor' },
    h(
      'header',
      { class: 'page-head' },
      h('h1', {}, 'XOR proof'),
      h(
        'p',
        { class: 'lede' },
        'NEAT starts from networks with no hidden nodes and must grow one to compute XOR. ',
        'This runs the Rust NEAT engine compiled to WebAssembly inside a Web Worker: each generation every genome is activated on the four cases, ',
        'scored with 4 − Σ error², and the population is speciated and bred.',
      ),
    ),
    errorBanner,
    h(
      'div',
      { class: 'xor-grid' },
      h(
        'div',
        { class: 'card card-controls' },
        h('h2', {}, 'Run'),
        h('div', { class: 'button-row' }, primary, reset),
        field('Seed', seedInput, 'Same seed and config, same run.'),
        field('Generation limit', maxGenInput),
        h(
          'details',
          { class: 'config' },
          h('summary', {}, 'NEAT config overrides'),
          field(
            'JSON',
            configInput,
            "Overrides of NeatConfig (the engine's XOR settings to start with). Applied on Start.",
          ),
        ),
        settingsError,
      ),
      h(
        'div',
        { class: 'card card-stats' },
        h('div', { class: 'status-row' }, statePill, solvedNote),
        h('div', { class: 'stats' }, gen.tile, best.tile, species.tile, popSize.tile, speed.tile),
        h(
          'div',
          { class: 'chart-head' },
          h('h2', {}, 'Fitness'),
          h('span', { class: 'legend-inline' }, 'best and mean per generation'),
        ),
        chartHolder,
      ),
      h(
        'div',
        { class: 'card card-network' },
        h('h2', {}, 'Network'),
        diagramHolder,
        h(
          'div',
          { class: 'legend' },
          h('span', { class: 'swatch swatch-pos' }),
          'positive weight',
          h('span', { class: 'swatch swatch-neg' }),
          'negative weight',
          h('span', { class: 'legend-note' }, 'width ∝ |weight|; disabled links hidden'),
        ),
        diagramCaption,
      ),
      h(
        'div',
        { class: 'card card-truth' },
        h('h2', {}, 'Truth table'),
        h(
          'table',
          { class: 'truth', testid: 'xor-truth' },
          h(
            'thead',
            {},
            h(
              'tr',
              {},
              h('th', {}, 'a'),
              h('th', {}, 'b'),
              h('th', {}, 'a xor b'),
              h('th', {}, 'output'),
              h('th', {}, ''),
            ),
          ),
          truthBody,
        ),
        h('p', { class: 'caption' }, 'Solved when all four outputs are on the right side of 0.5.'),
      ),
    ),
  );
  setChildren(container, view);
  const chart = new FitnessChart(chartHolder, { height: 180, maxFitness: XOR_MAX_FITNESS });

  function renderTruth(outputs: readonly number[]): void {
    setChildren(
      truthBody,
      ...XOR_CASES.map((c, i) => {
        const out = outputs[i];
        const known = out !== undefined && Number.isFinite(out);
        const right = known && isCaseRight(out, c.target);
        return h(
          'tr',
          { class: known ? (right ? 'right' : 'wrong') : '' },
          h('td', {}, c.inputs[0]),
          h('td', {}, c.inputs[1]),
          h('td', {}, c.target),
          h('td', { class: 'num' }, formatOutput(out)),
          h('td', { class: 'mark' }, known ? (right ? '✓' : '✗') : ''),
        );
      }),
    );
  }
  renderTruth([]);

  function setState(next: RunState): void {
    state = next;
    statePill.textContent = state === 'loading' && workerReady ? STATE_TEXT.idle : STATE_TEXT[state];
    statePill.dataset.state = state;
    primary.textContent =
      state === 'running'
        ? 'Pause'
        : state === 'paused'
          ? 'Resume'
          : state === 'idle' || state === 'loading'
            ? 'Start'
            : 'Start again';
    for (const el of [seedInput, maxGenInput, configInput]) el.disabled = state === 'running' || state === 'paused';
  }

  function showProgress(p: XorProgress): void {
    gen.value.textContent = formatCount(p.generation);
    best.value.textContent = formatFitness(p.bestFitness);
    species.value.textContent = formatCount(p.species);
    popSize.value.textContent = formatCount(p.populationSize);
    speed.value.textContent = formatRate(p.generationsPerSecond, 'gen');
    renderTruth(p.shownOutputs);
    chart.update(p.history, null);
    if (p.network) {
      setChildren(
        diagramHolder,
        renderNetworkDiagram(p.network, {
          width: DIAGRAM_W,
          height: DIAGRAM_H,
          inputNames: ['a', 'b'],
          outputNames: ['y'],
        }),
      );
      const hidden = p.network.nodes.filter((n) => n.kind === 'hidden').length;
      const enabled = p.network.links.filter((l) => l.enabled).length;
      diagramCaption.textContent = `${hidden} hidden node${hidden === 1 ? '' : 's'}, ${enabled} enabled link${enabled === 1 ? '' : 's'} (of ${p.network.links.length}).`;
    }
    if (p.solvedAt !== null) {
      solvedNote.hidden = false;
      solvedNote.textContent = `XOR solved at generation ${p.solvedAt}`;
    }
  }

  function showError(during: string, message: string, fatal: boolean): void {
    errorTitle.textContent = `Error while ${during}${fatal ? ' — the worker was restarted' : ''}`;
    errorText.textContent = message;
    errorBanner.hidden = false;
  }

  function onMessage(msg: WorkerToMain): void {
    switch (msg.type) {
      case 'ready':
        // The engine's XOR config (the one `npm run bench:neat` runs) is where the page starts.
        if (configInput.value === '') configInput.value = msg.configJson;
        workerReady = true;
        if (state === 'loading') setState('idle');
        break;
      case 'xor/progress':
        showProgress(msg.progress);
        break;
      case 'xor/stopped':
        showProgress(msg.progress);
        setState(msg.reason === 'solved' ? 'solved' : msg.reason === 'paused' ? 'paused' : 'limit');
        break;
      case 'error':
        showError(msg.during, msg.message, msg.fatal);
        if (msg.fatal) {
          workerReady = false;
          client.warmUp();
        }
        // An error ends the run in the worker (it stops stepping), so the page stops too.
        if (state === 'running' || state === 'paused' || msg.fatal) setState(msg.fatal ? 'loading' : 'failed');
        break;
    }
  }

  const client = new XorWorkerClient(onMessage);
  client.warmUp();

  function readSettings(): XorRunSettings | null {
    const input: SettingsInput = {
      seed: seedInput.value,
      maxGenerations: maxGenInput.value,
      configJson: configInput.value,
    };
    const parsed = parseXorSettings(input);
    if (!parsed.ok) {
      settingsError.textContent = parsed.error;
      settingsError.hidden = false;
      return null;
    }
    settingsError.hidden = true;
    return parsed.settings;
  }

  function clearResults(): void {
    for (const t of [gen, best, species, popSize, speed]) t.value.textContent = '–';
    solvedNote.hidden = true;
    renderTruth([]);
    chart.clear();
    setChildren(
      diagramHolder,
      h('p', { class: 'placeholder' }, 'The best network appears here once evolution starts.'),
    );
    diagramCaption.textContent = '';
  }

  primary.addEventListener('click', () => {
    if (state === 'running') {
      client.send({ type: 'xor/pause' });
      return;
    }
    if (state === 'paused') {
      client.send({ type: 'xor/resume' });
      setState('running');
      return;
    }
    const settings = readSettings();
    if (!settings) return;
    clearResults();
    errorBanner.hidden = true;
    runNumber += 1;
    statePill.dataset.run = String(runNumber);
    client.send({ type: 'xor/start', settings });
    setState('running');
  });

  reset.addEventListener('click', () => {
    client.terminate();
    workerReady = false;
    clearResults();
    errorBanner.hidden = true;
    setState('loading');
    client.warmUp();
  });

  setState('loading');
  return () => {
    client.terminate();
    chart.destroy();
  };
}

/** The page's entry in the app's page list. */
export const xorPage: PageDefinition = {
  path: 'xor',
  title: 'XOR proof',
  mount,
};
