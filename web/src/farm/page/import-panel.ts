/**
 * The farm's "Bring your own creature" card (issue 10): pick or drop a
 * rigged `.glb` / self-contained `.gltf`; the import worker turns it into a
 * creature (never on the main thread), the preview draws the bodies over the
 * original mesh, the report says what was built. Merge threshold,
 * density, joint-limit scale, scale and the feet re-import on change; a body
 * far from the usual size of its kind gets a warning with the scale that
 * fixes it; *Try an example model* loads one of `public/models/`; *Download
 * creature file* saves the creature; *Evolve* starts the selected
 * environment on a task template (stand, stand up from lying, walk forward,
 * turn in place, raise a part), whose description (what it rewards) shows
 * before Evolve. A refused file shows the importer's message and the page
 * keeps working.
 *
 * The card's drop zone handles its own drops (preventDefault +
 * stopPropagation), so a page-level file drop handler never sees them.
 */
import { MAX_MODEL_BYTES } from '../../protocol/import';
import { ImportPreview } from '../../scene/import-preview';
import { button, h } from '../../ui/dom';
import { downloadFile } from '../../ui/download';
import { ImportClient } from '../../workers/import-client';
import {
  creatureNameFor,
  parseImportResult,
  templateTaskFiles,
  type ImportedCreature,
  type TaskTemplateFile,
} from '../../creature/imported-creature';
import { readSkinSource } from '../skin-binding';
import { setText, type FarmContext } from './context';

function numberField(
  label: string,
  testid: string,
  value: number,
  min: number,
  max: number,
  step: number,
  title: string,
): { label: HTMLLabelElement; input: HTMLInputElement } {
  const input = h('input', {
    testid,
    attrs: { type: 'number', min: String(min), max: String(max), step: String(step), value: String(value), title },
  });
  return { label: h('label', { class: 'field' }, h('span', { class: 'field-label' }, label), input), input };
}

/** `feet` with `part` added, or taken out if it was one (the preview's click, in part order kept). */
function toggledFoot(feet: readonly string[], part: string): string[] {
  return feet.includes(part) ? feet.filter((f) => f !== part) : [...feet, part];
}

/** The example models of `public/models/` (LICENSES.md there), with what they are. */
export const EXAMPLE_MODELS: readonly { file: string; title: string }[] = [
  { file: 'dog.glb', title: 'Dog (four legs)' },
  { file: 'spider-animations.glb', title: 'Spider (eight legs)' },
  { file: 'RiggedFigure.glb', title: 'Figure (two legs)' },
  { file: 'bird-animations.glb', title: 'Bird (two legs, wings)' },
  { file: 'dragon-animations.glb', title: 'Dragon (four legs, wings, tail)' },
  { file: 'snake-animations.glb', title: 'Snake (no legs)' },
  { file: 'RiggedSimple.glb', title: 'Two-bone cylinder' },
];

const TEMPLATE_LABELS: Record<TaskTemplateFile['kind'], string> = {
  stand: 'Stand',
  'stand-up': 'Stand up from lying',
  walk: 'Walk forward',
  turn: 'Turn in place',
  raise: 'Raise',
};

export function importPanel(ctx: FarmContext): { element: HTMLElement; reveal(): void; destroy(): void } {
  const fileInput = h('input', {
    testid: 'import-file',
    attrs: {
      type: 'file',
      accept: '.glb,.gltf,model/gltf-binary,model/gltf+json',
      'aria-label': 'Choose a rigged glTF model',
    },
  });
  const drop = h(
    'div',
    { class: 'import-drop', testid: 'import-drop' },
    h('span', {}, 'Drop a rigged .glb or .gltf here, or '),
    fileInput,
  );
  const merge = numberField(
    'Merge threshold',
    'import-merge',
    0.02,
    0,
    0.5,
    0.005,
    'Share of the vertices a bone must move to get its own body; smaller bones merge into their parent. Empty: the finest rig that holds its rest pose',
  );
  // Empty by default: the importer chooses the body detail (`detail` in the result).
  merge.input.value = '';
  merge.input.placeholder = 'auto';
  const density = numberField('Density kg/m³', 'import-density', 1000, 10, 20000, 50, 'Density of every body');
  const limits = numberField(
    'Joint-limit scale',
    'import-limits',
    1,
    0.25,
    4,
    0.05,
    'Multiplies every joint limit of the import',
  );
  const scale = numberField(
    'Scale',
    'import-scale',
    1,
    0.001,
    1000,
    0.05,
    'Multiplies the size the importer infers (a model built 4× too large: 0.25)',
  );
  const exampleSelect = h(
    'select',
    { testid: 'import-example', attrs: { 'aria-label': 'Example model' } },
    ...EXAMPLE_MODELS.map((m) => h('option', { attrs: { value: m.file } }, m.title)),
  );
  const exampleBtn = h(
    'button',
    {
      class: 'btn',
      testid: 'import-example-load',
      attrs: {
        type: 'button',
        title: 'Import one of the example models that come with the page (CC0 / CC-BY, see models/LICENSES.md)',
      },
    },
    'Try it',
  );
  const sizeBtn = h(
    'button',
    { class: 'btn', testid: 'import-use-scale', attrs: { type: 'button' } },
    'Use that scale',
  );
  const sizeNote = h('div', { class: 'import-size-warning', testid: 'import-size-warning', hidden: true });
  const feetNote = h('p', { class: 'import-feet', testid: 'import-feet' });
  const feetChoice = h('div', { class: 'import-feet-choice', testid: 'import-feet-choice' });
  const templateText = h('p', { class: 'task-blurb', testid: 'import-template-description' });
  const raiseSelect = h('select', { testid: 'import-raise', attrs: { 'aria-label': 'Part the raise template lifts' } });
  const note = h(
    'p',
    { class: 'import-note', testid: 'import-note', attrs: { 'aria-live': 'polite' } },
    'No model yet.',
  );
  const warnings = h('ul', { class: 'import-warnings', testid: 'import-warnings' });
  const canvas = h('canvas', { class: 'import-preview', testid: 'import-preview' });
  const meshBox = h('input', { testid: 'import-show-mesh', attrs: { type: 'checkbox', checked: '' } });
  const bodiesBox = h('input', { testid: 'import-show-bodies', attrs: { type: 'checkbox', checked: '' } });
  const templateSelect = h('select', { testid: 'import-template', attrs: { 'aria-label': 'Task template' } });
  const evolveBtn = button(
    {
      class: 'btn btn-primary',
      testid: 'import-evolve',
      title: 'Start the selected environment on this creature and template',
    },
    'Evolve',
  );
  const downloadBtn = h(
    'button',
    { class: 'btn', testid: 'import-download', attrs: { type: 'button' } },
    'Download creature file',
  );
  const result = h(
    'div',
    { class: 'import-result', hidden: true },
    canvas,
    h(
      'div',
      { class: 'check-row' },
      h('label', { class: 'check' }, meshBox, 'Model'),
      h('label', { class: 'check' }, bodiesBox, 'Bodies'),
    ),
    feetNote,
    h('details', { class: 'import-feet-details' }, h('summary', {}, 'Change the feet'), feetChoice),
    h('label', { class: 'field' }, h('span', { class: 'field-label' }, 'Template'), templateSelect),
    templateText,
    h('label', { class: 'field' }, h('span', { class: 'field-label' }, 'Raise part'), raiseSelect),
    h('div', { class: 'button-row' }, evolveBtn, downloadBtn),
  );
  const element = h(
    'div',
    { class: 'import-panel', testid: 'farm-import' },
    h('h3', { class: 'panel-title' }, 'Bring your own creature'),
    drop,
    h(
      'div',
      { class: 'import-example-row' },
      h('span', {}, 'No model at hand? Try an example: '),
      exampleSelect,
      exampleBtn,
    ),
    h('div', { class: 'import-options' }, merge.label, density.label, limits.label, scale.label),
    note,
    sizeNote,
    warnings,
    result,
  );

  let client: ImportClient | null = null;
  let preview: ImportPreview | null = null;
  let model: { name: string; bytes: ArrayBuffer } | null = null;
  let imported: ImportedCreature | null = null;
  /** The user's choice of feet (part names), or null for the detected ones. */
  let chosenFeet: string[] | null = null;
  let serial = 0;

  const fail = (message: string): void => {
    note.dataset.state = 'error';
    setText(note, message);
    warnings.replaceChildren();
  };

  const optionsJson = (fileName: string): string => {
    const n = (input: HTMLInputElement, fallback: number): number =>
      Number.isFinite(input.valueAsNumber) ? input.valueAsNumber : fallback;
    const raise =
      imported && raiseSelect.value && imported.partNames.includes(raiseSelect.value) ? raiseSelect.value : undefined;
    return JSON.stringify({
      name: creatureNameFor(fileName),
      fileName,
      mergeThreshold: Number.isFinite(merge.input.valueAsNumber) ? merge.input.valueAsNumber : undefined,
      density: n(density.input, 1000),
      limitScale: n(limits.input, 1),
      scale: n(scale.input, 1),
      raisePart: raise,
      feet: chosenFeet ?? undefined,
    });
  };

  async function runImport(): Promise<void> {
    if (!model) return;
    if (!ctx.module) {
      fail('The simulation module is still loading; try again in a moment.');
      return;
    }
    client ??= new ImportClient(ctx.module);
    const mine = ++serial;
    note.dataset.state = 'busy';
    setText(note, `Importing ${model.name}…`);
    let c: ImportedCreature;
    try {
      // The worker takes its own copy (transferred); the preview keeps `model.bytes`.
      c = parseImportResult(await client.run(model.bytes.slice(0), optionsJson(model.name)));
    } catch (err) {
      if (mine !== serial) return;
      imported = null;
      result.hidden = true;
      fail(`${model.name}: ${err instanceof Error ? err.message : String(err)}`);
      return;
    }
    if (mine !== serial || ctx.disposed) return;
    imported = c;
    // The 3D view draws this creature as its model whenever an environment runs it,
    // and *Export animation* writes its clip on this model.
    try {
      const source = readSkinSource(c.creatureJson);
      if (source) ctx.models.put(source.hash, model.name, model.bytes);
    } catch {
      // A binding the view cannot read: the creature is drawn as bodies, and the view says why.
    }
    const r = c.report;
    note.dataset.state = 'ok';
    note.dataset.parts = String(r.parts);
    setText(
      note,
      `${model.name}: ${r.bones} bones (${r.weightedBones} weighted) → ${r.parts} parts, ${r.joints} joints (${r.hinges} hinges); ${r.sizeM.toFixed(2)} m, ${r.massKg.toFixed(1)} kg; ${r.scaleReason}`,
    );
    merge.input.placeholder = c.detail ? `auto (${c.detail.mergeThreshold})` : 'auto';
    warnings.replaceChildren(
      ...(c.detail ? [h('li', { testid: 'import-detail' }, c.detail.summary)] : []),
      ...r.warnings.map((w) => h('li', {}, w)),
    );
    sizeNote.hidden = c.sizeWarning === null;
    if (c.sizeWarning !== null) {
      sizeBtn.dataset.scale = String(c.suggestedScale ?? 1);
      setText(sizeBtn, `Use scale ${c.suggestedScale ?? 1}`);
      sizeNote.replaceChildren(h('span', {}, `Size: ${c.sizeWarning}. `), sizeBtn);
    }
    setText(
      feetNote,
      c.feet.length > 0
        ? `Feet (${c.feet.length} legs, ${c.legMetres.toFixed(2)} m long): ${c.feet.join(', ')}${chosenFeet ? ' (your choice)' : ''}`
        : 'No feet found (no paired parts rest on the ground): walk becomes a crawl.',
    );
    feetChoice.replaceChildren(
      ...c.partNames.slice(1).map((p) => {
        const box = h('input', { attrs: { type: 'checkbox', value: p } });
        box.checked = c.feet.includes(p);
        return h('label', { class: 'check' }, box, p);
      }),
    );
    const chosenTemplate = templateSelect.value;
    const label = (t: TaskTemplateFile): string =>
      t.kind === 'raise' ? `Raise ${c.raisePart}` : TEMPLATE_LABELS[t.kind];
    templateSelect.replaceChildren(
      ...c.templates.map((t) =>
        h('option', { attrs: { value: t.kind, title: t.description } }, `${label(t)} (${t.name})`),
      ),
    );
    if (chosenTemplate) templateSelect.value = chosenTemplate;
    showTemplateText();
    raiseSelect.replaceChildren(...c.partNames.slice(1).map((p) => h('option', { attrs: { value: p } }, p)));
    raiseSelect.value = c.raisePart;
    result.hidden = false;
    try {
      preview ??= new ImportPreview(canvas);
      preview.onPick = pickFoot;
      await preview.show(c, model.bytes);
      if (!preview.meshShown)
        setText(note, `${note.textContent ?? ''} (three.js could not draw the model itself; the bodies are shown)`);
    } catch (err) {
      // No WebGL: the report and the buttons still work.
      canvas.hidden = true;
      setText(note, `${note.textContent ?? ''} (no preview: ${err instanceof Error ? err.message : String(err)})`);
    }
  }

  function showTemplateText(): void {
    const t = imported?.templates.find((x) => x.kind === templateSelect.value) ?? imported?.templates[0];
    setText(templateText, t ? t.description : '');
  }

  function takeModel(name: string, bytes: ArrayBuffer): void {
    model = { name, bytes };
    imported = null;
    chosenFeet = null;
    void runImport();
  }

  function takeFile(file: File | undefined): void {
    if (!file) return;
    if (file.size > MAX_MODEL_BYTES) {
      fail(`${file.name}: ${(file.size / 2 ** 20).toFixed(1)} MiB; models over 64 MiB are refused`);
      return;
    }
    void file.arrayBuffer().then(
      (bytes) => takeModel(file.name, bytes),
      (err: unknown) => fail(`${file.name}: could not be read (${err instanceof Error ? err.message : String(err)})`),
    );
  }

  fileInput.addEventListener('change', () => {
    takeFile(fileInput.files?.[0]);
    fileInput.value = '';
  });
  drop.addEventListener('dragover', (e) => {
    e.preventDefault();
    e.stopPropagation();
    drop.classList.add('drag-over');
  });
  drop.addEventListener('dragleave', () => drop.classList.remove('drag-over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    e.stopPropagation();
    drop.classList.remove('drag-over');
    takeFile(e.dataTransfer?.files[0]);
  });
  exampleBtn.addEventListener('click', () => {
    const file = exampleSelect.value;
    note.dataset.state = 'busy';
    setText(note, `Fetching ${file}…`);
    const load = async (): Promise<void> => {
      const res = await fetch(`models/${file}`);
      if (!res.ok) throw new Error(`HTTP ${res.status} ${res.statusText}`);
      const bytes = await res.arrayBuffer();
      if (bytes.byteLength > MAX_MODEL_BYTES) throw new Error('larger than 64 MiB');
      takeModel(file, bytes);
    };
    load().catch((err: unknown) =>
      fail(`models/${file}: could not be fetched (${err instanceof Error ? err.message : String(err)})`),
    );
  });
  sizeBtn.addEventListener('click', () => {
    const v = Number(sizeBtn.dataset.scale);
    if (!Number.isFinite(v) || v <= 0) return;
    scale.input.value = String(Math.min(1000, Math.max(0.001, v)));
    void runImport();
  });
  feetChoice.addEventListener('change', () => {
    chosenFeet = [...feetChoice.querySelectorAll('input')].filter((b) => b.checked).map((b) => b.value);
    void runImport();
  });
  // A click on a part in the preview toggles it as a foot, as its box under *Change the feet* does.
  const pickFoot = (part: string): void => {
    if (!imported) return;
    chosenFeet = toggledFoot(chosenFeet ?? imported.feet, part);
    void runImport();
  };
  templateSelect.addEventListener('change', showTemplateText);
  for (const input of [merge.input, density.input, limits.input, scale.input])
    input.addEventListener('change', () => void runImport());
  raiseSelect.addEventListener('change', () => void runImport());
  const toggles = (): void => preview?.setVisible(meshBox.checked, bodiesBox.checked);
  meshBox.addEventListener('change', toggles);
  bodiesBox.addEventListener('change', toggles);

  downloadBtn.addEventListener('click', () => {
    if (imported) downloadFile(`${imported.name}.creature.json`, imported.creatureJson, 'application/json');
  });
  evolveBtn.addEventListener('click', () => {
    const c = imported;
    const t = c?.templates.find((x) => x.kind === templateSelect.value) ?? c?.templates[0];
    if (!c || !t) return;
    try {
      ctx.actions.evolveFiles(templateTaskFiles(c, t));
    } catch (err) {
      fail(`${t.name}: ${err instanceof Error ? err.message : String(err)}`);
    }
  });

  return {
    element,
    reveal() {
      element.scrollIntoView({ block: 'start', behavior: 'smooth' });
      exampleSelect.focus({ preventScroll: true });
    },
    destroy() {
      client?.terminate();
      preview?.dispose();
    },
  };
}
