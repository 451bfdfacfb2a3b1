/**
 * Helpers of the farm's browser tests: open the farm with small settings
 * (see web/src/farm/url-options.ts: a population of a few creatures and a
 * short episode keep each generation well under a second on 2 cores), and
 * read the page's read-only test hooks (`window.__farm`).
 */
import type { Browser, Page } from '@playwright/test';
import type { FarmHooks } from '../web/src/farm/test-hooks';
import { expect, watchBrowserProblems } from './fixtures';

/** What the tests read of one environment. */
export type EnvSnapshot = FarmHooks['envs'][number];

/** Opens `#/farm?<query>` and waits until the first environment is ready (or fails with its error). */
export async function openFarm(page: Page, query: string): Promise<void> {
  await page.goto(`./#/farm?${query}`);
  await expect(page.getByTestId('scene-canvas')).toBeVisible({ timeout: 30_000 });
  await expect
    .poll(
      async () => {
        const envs = await envStates(page);
        const failed = envs.find((e) => e.error && e.status === 'failed');
        if (failed) throw new Error(`environment ${failed.id} failed: ${failed.error}`);
        return envs.length > 0 && envs.every((e) => e.status !== 'loading');
      },
      { timeout: 60_000 },
    )
    .toBe(true);
}

/** Every environment's state, from the page's hooks. */
export async function envStates(page: Page): Promise<EnvSnapshot[]> {
  return page.evaluate(() => (window.__farm ? window.__farm.envs.map((e) => ({ ...e })) : []));
}

/** The first (selected at start) environment. */
export async function firstEnv(page: Page): Promise<EnvSnapshot> {
  const envs = await envStates(page);
  const e = envs[0];
  if (!e) throw new Error('the farm has no environment');
  return e;
}

/** The number on the Generation tile. */
export async function shownGeneration(page: Page): Promise<number> {
  const text = (await page.getByTestId('farm-generation').textContent()) ?? '';
  return Number(text.replace(/\s/g, ''));
}

/** Presses Step until the first environment awaits `generation` (one generation a press, each waited for). */
export async function stepTo(page: Page, generation: number): Promise<void> {
  for (;;) {
    const before = (await firstEnv(page)).generation;
    if (before >= generation) return;
    await page.getByTestId('farm-step').click();
    await expect
      .poll(
        async () => {
          const e = await firstEnv(page);
          if (e.error) throw new Error(e.error);
          return e.generation > before && e.status !== 'running' && e.status !== 'pausing';
        },
        { timeout: 60_000 },
      )
      .toBe(true);
  }
}

/**
 * The reference a continued run is compared with: `generations` generations
 * of `#/farm?<query>` in one go, in a fresh browser context (its own
 * storage); the best and mean fitness per generation.
 */
export async function uninterruptedHistory(
  browser: Browser,
  query: string,
  generations: number,
): Promise<EnvSnapshot['history']> {
  const context = await browser.newContext();
  try {
    const page = await context.newPage();
    const problems = watchBrowserProblems(page);
    await openFarm(page, query);
    await stepTo(page, generations);
    const history = (await firstEnv(page)).history;
    expect(problems, 'console errors in the reference run').toEqual([]);
    return history;
  } finally {
    await context.close();
  }
}
