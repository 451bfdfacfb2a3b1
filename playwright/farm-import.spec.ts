/**
 * Bring your own creature on the farm: a rigged glTF picked in the panel is
 * imported in a worker, its parts are reported and drawn, *Evolve* on the
 * stand template runs a generation of it and *Export animation* writes the
 * clip on the model's own rig; bad files show the importer's
 * message and the page keeps working.
 */
import { readModel } from '../scripts/lib/models.mjs';
import { readFileSync } from 'node:fs';
import { expect, test } from './fixtures';
import { envStates, openFarm } from './farm-helpers';

test('an imported figure evolves the stand template', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=6&episode=1');
  const figure = Buffer.from(readModel('RiggedFigure.glb'));
  await page
    .getByTestId('import-file')
    .setInputFiles({ name: 'RiggedFigure.glb', mimeType: 'model/gltf-binary', buffer: figure });
  const note = page.getByTestId('import-note');
  await expect(note).toHaveText(/19 bones \(19 weighted\) → 15 parts, 14 joints/, { timeout: 30_000 });
  await expect(note).toHaveAttribute('data-parts', '15');
  await expect(page.getByTestId('import-preview')).toBeVisible();

  // The creature file downloads as it was imported, naming its source model.
  const download = page.waitForEvent('download');
  await page.getByTestId('import-download').click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('riggedfigure.creature.json');
  const creature = JSON.parse(readFileSync(await file.path(), 'utf8')) as {
    parts: unknown[];
    source: { file: string; bytes: number };
  };
  expect(creature.parts).toHaveLength(15);
  expect(creature.source).toMatchObject({ file: 'RiggedFigure.glb', bytes: figure.length });

  await page.getByTestId('import-template').selectOption('stand');
  await page.getByTestId('import-evolve').click();
  await expect.poll(async () => (await envStates(page))[0]?.task, { timeout: 30_000 }).toBe('riggedfigure-stand');
  await expect.poll(async () => (await envStates(page))[0]?.status, { timeout: 60_000 }).toBe('ready');
  await page.getByTestId('farm-start').click();
  await expect
    .poll(
      async () => {
        const e = (await envStates(page))[0];
        if (e?.error) throw new Error(e.error);
        return e?.generationsDone ?? 0;
      },
      { timeout: 120_000 },
    )
    .toBeGreaterThanOrEqual(1);

  // Export animation on the imported creature: the clip on the model's own rig.
  const glb = page.waitForEvent('download');
  await page.getByTestId('farm-export').click();
  const exported = await glb;
  expect(exported.suggestedFilename()).toMatch(/^riggedfigure-stand-gen\d+-rig\.glb$/);
  const bytes = readFileSync(await exported.path());
  expect(bytes.subarray(0, 4).toString('latin1')).toBe('glTF');
  expect(bytes.length).toBeGreaterThan(figure.length);
  await expect(page.getByTestId('farm-share-note')).toHaveText(/on the rig of RiggedFigure\.glb/);
});

test('bad files show the importer message and the page keeps working', async ({ page }) => {
  await openFarm(page, 'task=quadbot-stand&mode=turbo&pop=6&episode=1');
  const note = page.getByTestId('import-note');
  const input = page.getByTestId('import-file');
  await input.setInputFiles({
    name: 'notes.glb',
    mimeType: 'model/gltf-binary',
    buffer: Buffer.from('these are not the bytes of a model'),
  });
  await expect(note).toHaveText(/notes\.glb: .*(not a glTF|neither)/i, { timeout: 30_000 });
  await expect(note).toHaveAttribute('data-state', 'error');
  const figure = Buffer.from(readModel('RiggedFigure.glb'));
  await input.setInputFiles({ name: 'cut.glb', mimeType: 'model/gltf-binary', buffer: figure.subarray(0, 2000) });
  await expect(note).toHaveText(/cut\.glb: .*(truncated|cut short|announces)/i, { timeout: 30_000 });
  // Still working: a good file imports after the bad ones, and the farm still evolves.
  await input.setInputFiles({
    name: 'RiggedSimple.glb',
    mimeType: 'model/gltf-binary',
    buffer: Buffer.from(readModel('RiggedSimple.glb')),
  });
  await expect(note).toHaveText(/→ 2 parts, 1 joints/, { timeout: 30_000 });
  await page.getByTestId('farm-start').click();
  await expect
    .poll(async () => (await envStates(page))[0]?.generationsDone ?? 0, { timeout: 120_000 })
    .toBeGreaterThanOrEqual(1);
});
