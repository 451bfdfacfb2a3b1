/**
 * The farm's "Take it home" card (issue 9): *Share* asks the selected
 * environment for the link payload of its last evaluated champion, copies
 * the link (`#/play?c=…`) to the clipboard and also shows it in a read-only
 * field with its length, for where the clipboard is refused; *Export
 * animation* downloads that champion's replay as `<task>-gen<N>.glb` at
 * the physics rate or 30 fps — for an imported creature whose model the
 * import panel has read, `<task>-gen<N>-rig.glb`: the original model with
 * the clip driving its bones (else the shapes, and the note says why);
 * *Loop*, *In place* and the clip name choose the clip (`ui/clip-options`),
 * the note says what it holds, and *Add to the last file* writes the next
 * clip into the last rig file exported this session (a stand, a walk loop
 * and a variant in one file);
 * *Download run* writes the whole run as
 * `<task>-seed<S>-gen<N>.run.json` (the CLI's format, with the population
 * checkpoint), all three enabled once a generation is done. N is always the
 * champion's generation and the notes say "champion of generation N (N + 1
 * evaluated)", the Generations tile's count (`championOfGeneration`). *Open run…*
 * picks a `.run.json` and continues it in the selected environment (as
 * dropping one on the page does).
 */
import type { ExportFps } from '../../protocol/env';
import { championFileStem, championOfGeneration, shareUrl } from '../../share/share-url';
import { button, h } from '../../ui/dom';
import { clipOptions } from '../../ui/clip-options';
import { downloadFile } from '../../ui/download';
import { creatureModelHash } from '../model-store';
import { runFileName } from '../run-files';
import { setText, type FarmContext } from './context';

export function takeHomePanel(ctx: FarmContext): HTMLElement {
  const shareBtn = button(
    { class: 'btn', testid: 'farm-share', title: 'Copy a link that replays the last champion' },
    'Share',
  );
  const exportBtn = button(
    { class: 'btn', testid: 'farm-export', title: 'Download the last champion’s replay as a glTF (.glb) animation' },
    'Export animation',
  );
  const downloadRunBtn = h(
    'button',
    {
      class: 'btn',
      testid: 'farm-download-run',
      attrs: {
        type: 'button',
        title: 'Save the whole run (population included) as a .run.json that can be continued here or with the CLI',
      },
    },
    'Download run',
  );
  const openRunInput = h('input', {
    testid: 'farm-open-run-input',
    hidden: true,
    attrs: { type: 'file', accept: '.json,application/json' },
  });
  const openRunBtn = button(
    {
      class: 'btn',
      testid: 'farm-open-run',
      title: 'Continue a .run.json from its last generation (or drop one on the page)',
    },
    'Open run…',
  );
  const fpsSelect = h(
    'select',
    { testid: 'farm-export-fps', attrs: { 'aria-label': 'Animation frame rate' } },
    h('option', { attrs: { value: '0' } }, 'physics rate'),
    h('option', { attrs: { value: '30' } }, '30 fps'),
  );
  const clip = clipOptions('farm-export');
  const addBox = h('input', { testid: 'farm-export-add', attrs: { type: 'checkbox' } });
  const addLabel = h(
    'label',
    { class: 'check', hidden: true, title: 'Write this clip into the rig file exported last, next to its clips' },
    addBox,
    'Add to the last file',
  );
  /** The last rig export: the next clip may go into it. */
  let lastRig: { hash: string; bytes: Uint8Array; name: string } | null = null;
  const linkField = h('input', {
    class: 'share-link',
    testid: 'farm-share-link',
    attrs: { type: 'text', readonly: '', 'aria-label': 'Share link', placeholder: 'the link appears here' },
  });
  const note = h('p', { class: 'take-home-note', testid: 'farm-share-note', attrs: { 'aria-live': 'polite' } });
  linkField.addEventListener('focus', () => linkField.select());

  const element = h(
    'div',
    { class: 'take-home', testid: 'farm-take-home' },
    h('h3', { class: 'panel-title' }, 'Take it home'),
    h('div', { class: 'button-row' }, shareBtn, exportBtn),
    h('div', { class: 'button-row' }, downloadRunBtn, openRunBtn, openRunInput),
    h(
      'label',
      { class: 'field take-home-fps' },
      h('span', { class: 'field-label' }, 'Animation frame rate'),
      fpsSelect,
    ),
    clip.element,
    addLabel,
    linkField,
    note,
  );

  const usable = (): boolean => {
    const m = ctx.selected?.model;
    return Boolean(m && m.last && m.status !== 'failed' && m.status !== 'loading');
  };
  const update = (): void => {
    shareBtn.disabled = !usable();
    exportBtn.disabled = !usable();
    downloadRunBtn.disabled = !usable();
  };
  ctx.signals.selectedEvent.add((what) => {
    if (what === 'generation' || what === 'status' || what === 'error' || what === 'ready') update();
  });
  ctx.signals.selection.add(() => {
    linkField.value = '';
    setText(note, '');
    update();
  });
  update();

  const fail = (what: string, err: unknown): void => {
    setText(note, `${what} failed: ${err instanceof Error ? err.message : String(err)}`);
    note.dataset.state = 'error';
  };

  shareBtn.addEventListener('click', () => {
    const env = ctx.selected;
    if (!env) return;
    shareBtn.disabled = true;
    env.share().then(
      async ({ value, generation }) => {
        const link = shareUrl(location.href, value);
        linkField.value = link;
        note.dataset.state = 'ok';
        let copied = false;
        try {
          await navigator.clipboard.writeText(link);
          copied = true;
        } catch {
          copied = false;
        }
        const where = copied ? 'Copied to the clipboard' : 'The clipboard was refused: copy it from the field';
        setText(note, `${where} — ${championOfGeneration(generation)}, ${link.length} characters.`);
        linkField.dataset.length = String(link.length);
        update();
      },
      (err: unknown) => {
        fail('Share', err);
        update();
      },
    );
  });

  exportBtn.addEventListener('click', () => {
    const env = ctx.selected;
    if (!env) return;
    const fps: ExportFps = fpsSelect.value === '30' ? 30 : 0;
    // An imported creature: its clip goes on the original model when the
    // import panel has read that model this session.
    const hash = creatureModelHash(env.settings.files.creatureJson);
    const model = hash ? ctx.models.get(hash) : null;
    const into = model && addBox.checked && lastRig?.hash === hash ? lastRig : null;
    exportBtn.disabled = true;
    env.exportAnimation(fps, into ? into.bytes.slice().buffer : model?.bytes, clip.choice()).then(
      ({ value, generation, note: holds }) => {
        const name = `${championFileStem(env.settings.files.id, generation)}${model ? '-rig' : ''}.glb`;
        downloadFile(name, value, 'model/gltf-binary');
        note.dataset.state = 'ok';
        const how = into
          ? ` on the rig of ${model?.file}, with the clips of ${into.name}`
          : model
            ? ` on the rig of ${model.file}`
            : hash
              ? ' (the bodies’ shapes: drop the creature’s model on “Bring your own creature” to export on its rig)'
              : '';
        setText(
          note,
          `Downloaded ${name}, the ${championOfGeneration(generation)} (${value.length} bytes)${how}${holds ? `: ${holds}` : ''}.`,
        );
        if (model && hash) {
          lastRig = { hash, bytes: value, name };
          addLabel.hidden = false;
        }
        update();
      },
      (err: unknown) => {
        fail('Export', err);
        update();
      },
    );
  });

  downloadRunBtn.addEventListener('click', () => {
    const env = ctx.selected;
    if (!env) return;
    downloadRunBtn.disabled = true;
    env.runFile().then(
      ({ value, generation }) => {
        // `generation` is the one the file continues from: its last champion's is one before.
        const champion = generation - 1;
        const name = runFileName(env.settings.files.id, env.settings.seed, champion);
        downloadFile(name, value, 'application/json');
        note.dataset.state = 'ok';
        setText(
          note,
          `Downloaded ${name} (${value.length} characters), up to the ${championOfGeneration(champion)}: Open run continues it here at generation ${generation}, \`npm run evolve -- --resume\` natively.`,
        );
        update();
      },
      (err: unknown) => {
        fail('Download run', err);
        update();
      },
    );
  });

  openRunBtn.addEventListener('click', () => openRunInput.click());
  openRunInput.addEventListener('change', () => {
    const file = openRunInput.files?.[0];
    openRunInput.value = '';
    if (file) void ctx.actions.openRunFile(file);
  });

  return element;
}
