/**
 * *Export on its model…* in the shared creature view (issue 10 §5): a share
 * link of an imported creature carries its creature file but not its model,
 * so the view asks for the model file and writes the clip on that model's
 * own rig. The link is the fixture `figure-stand.embedded.link` (RiggedFigure
 * imported with its templates, its stand champion after 30 generations).
 * Picking RiggedFigure.glb downloads `<task>-gen<N>-rig.glb`: the original
 * model (its skins and nodes) plus one more clip. Picking another model is
 * refused with the reason, and the view keeps working. The export buttons
 * fit inside their card (issue 19 §4). With *Loop*, *In place* and a clip
 * name, picking the file just exported adds a loop to it (issue 20), and the
 * note states the loop's period and closure.
 * (`tests/gltf-rig-export.test.ts` validates such files with the Khronos
 * validator and checks the bones' world rotations.)
 */
import { readModel } from '../scripts/lib/models.mjs';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { PlayHooks } from '../web/src/play/play-hooks';
import { expect, test } from './fixtures';

const LINK = readFileSync(
  join(import.meta.dirname, '..', 'rust', 'sim-wasm', 'tests', 'links', 'figure-stand.embedded.link'),
  'utf8',
).trim();

/** The JSON chunk of a GLB file. */
function glbJson(bytes: Buffer): { nodes: unknown[]; skins?: unknown[]; animations?: Array<{ name?: string }> } {
  expect(bytes.readUInt32LE(0)).toBe(0x46546c67); // "glTF"
  const length = bytes.readUInt32LE(12);
  expect(bytes.readUInt32LE(16)).toBe(0x4e4f534a); // "JSON"
  return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8')) as ReturnType<typeof glbJson>;
}

test('a shared imported creature exports its clip on the model the user picks', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto(`./#/play?c=${LINK}`);
  await expect
    .poll(() => page.evaluate(() => (window as { __play?: PlayHooks }).__play?.state), { timeout: 60_000 })
    .toBe('shown');
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical');
  // The export buttons stay inside their card (issue 19 §4: the last one was clipped).
  const card = await page.getByTestId('play-page').locator('aside.card').boundingBox();
  for (const id of ['play-download', 'play-export', 'play-export-rig']) {
    const box = await page.getByTestId(id).boundingBox();
    expect(card && box && box.x + box.width <= card.x + card.width - 1, `${id} inside its card`).toBe(true);
  }

  const model = Buffer.from(readModel('RiggedFigure.glb'));
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page
      .getByTestId('play-export-rig-input')
      .setInputFiles({ name: 'RiggedFigure.glb', mimeType: 'model/gltf-binary', buffer: model }),
  ]);
  expect(download.suggestedFilename()).toMatch(/^figure-stand-gen29-rig\.glb$/);
  await expect(page.getByTestId('play-action-note')).toHaveText(/on the rig of RiggedFigure\.glb/);
  const original = glbJson(model);
  const exported = glbJson(readFileSync(await download.path()));
  expect(exported.nodes.length).toBe(original.nodes.length);
  expect(exported.skins?.length).toBe(original.skins?.length);
  expect(exported.animations?.length).toBe((original.animations?.length ?? 0) + 1);

  // A loop named "walk-loop", in place, added to the file just exported (issue 20).
  await page.getByTestId('play-export-loop').check();
  await page.getByTestId('play-export-in-place').check();
  await page.getByTestId('play-export-name').fill('walk-loop');
  const [second] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('play-export-rig-input').setInputFiles({
      name: 'figure-rig.glb',
      mimeType: 'model/gltf-binary',
      buffer: readFileSync(await download.path()),
    }),
  ]);
  await expect(page.getByTestId('play-action-note')).toHaveText(
    /a loop of \d+ frames \([\d.]+ s\) from [\d.]+ s into the episode, closing within [\d.]+° \/ [\d.]+ cm relative to the root.*; in place/,
  );
  const both = glbJson(readFileSync(await second.path()));
  expect(both.nodes.length).toBe(original.nodes.length);
  expect(both.animations?.map((a) => a.name).slice(-2)).toEqual([exported.animations?.at(-1)?.name, 'walk-loop']);

  // Another model is not this creature's: refused, and said.
  await page.getByTestId('play-export-rig-input').setInputFiles({
    name: 'RiggedSimple.glb',
    mimeType: 'model/gltf-binary',
    buffer: Buffer.from(readModel('RiggedSimple.glb')),
  });
  await expect(page.getByTestId('play-action-note')).toHaveText(
    /Export failed: .*this model \(15104 bytes, hash [0-9a-f]{16}\) is not the one the creature 'figure' was imported from \('RiggedFigure\.glb'/,
  );
  await expect(page.getByTestId('play-verdict')).toHaveAttribute('data-state', 'identical');
});
