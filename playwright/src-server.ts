/**
 * The files `#/play?src=` tests fetch, made in Node from the WASM build (a
 * quadbot-stand run of two generations: its `.run.json` and its champion's
 * `.genome.json`), served by the test's own HTTPS server on 127.0.0.1 (a
 * throw-away self-signed certificate made with `openssl`; the page's
 * Content-Security-Policy lets it fetch other sites over https only). It is
 * another origin than the page (localhost), so the browser applies CORS
 * for real. Paths under `/cors/` send `Access-Control-Allow-Origin: *`,
 * `/nocors/` do not; `/cors/big.run.json` streams more than the page's cap
 * without a Content-Length; anything else is a 404.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer, type Server } from 'node:https';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import init, { SimEnvironment } from '../web/src/wasm/pkg/creature_farm.js';

const file = (name: string): string =>
  readFileSync(fileURLToPath(new URL(`../web/public/creatures/${name}`, import.meta.url)), 'utf8');

/** Bytes `/cors/big.run.json` streams: past the page's 16 MiB cap. */
const BIG_BYTES = 17 * 1024 * 1024;

export interface SrcFiles {
  /** `https://127.0.0.1:<port>` */
  origin: string;
  runFile: string;
  genomeJson: string;
  /** The champion the run file stores. */
  champion: { generation: number; fitness: number };
  close(): Promise<void>;
}

/** A self-signed certificate for 127.0.0.1, valid for a day. */
function certificate(): { key: Buffer; cert: Buffer } {
  const dir = mkdtempSync(join(tmpdir(), 'src-server-'));
  try {
    const key = join(dir, 'key.pem');
    const cert = join(dir, 'cert.pem');
    execFileSync(
      'openssl',
      [
        'req',
        '-x509',
        '-newkey',
        'ec',
        '-pkeyopt',
        'ec_paramgen_curve:prime256v1',
        '-nodes',
        '-keyout',
        key,
        '-out',
        cert,
        '-days',
        '1',
        '-subj',
        '/CN=127.0.0.1',
        '-addext',
        'subjectAltName=IP:127.0.0.1',
      ],
      { stdio: 'ignore' },
    );
    return { key: readFileSync(key), cert: readFileSync(cert) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The files: a two-generation quadbot-stand run (seed 2, population 6) and its champion. */
export async function srcFixtures(): Promise<Pick<SrcFiles, 'runFile' | 'genomeJson' | 'champion'>> {
  await init({
    module_or_path: readFileSync(fileURLToPath(new URL('../web/src/wasm/pkg/creature_farm_bg.wasm', import.meta.url))),
  });
  const env = new SimEnvironment(
    file('quadbot-stand.task.json'),
    file('quadbot.creature.json'),
    2,
    '{"population_size": 6}',
  );
  for (let g = 0; g < 2; g += 1) {
    env.beginGeneration();
    const batch = env.evaluateRange(0, env.populationSize());
    env.advance(batch.fitness, batch.flags, batch.fitness.length * env.frames());
    batch.free();
  }
  const runFile = env.runFile();
  const genomeJson = env.championJson();
  env.free();
  const champion = (JSON.parse(runFile) as { champion: { generation: number; fitness: number } }).champion;
  return { runFile, genomeJson, champion };
}

/** Makes the files and starts the server. */
export async function serveSrcFiles(): Promise<SrcFiles> {
  const { runFile, genomeJson, champion } = await srcFixtures();
  const server: Server = createServer(certificate(), (req, res) => {
    const path = req.url ?? '/';
    if (path.startsWith('/cors/')) res.setHeader('Access-Control-Allow-Origin', '*');
    const name = path.replace(/^\/(no)?cors\//, '');
    if (name === 'champion.run.json' || name === 'champion.genome.json') {
      res.setHeader('Content-Type', 'application/json');
      res.end(name === 'champion.run.json' ? runFile : genomeJson);
    } else if (name === 'big.run.json' && path.startsWith('/cors/')) {
      // Chunked, no Content-Length: the page must stop reading by itself.
      res.setHeader('Content-Type', 'application/json');
      const chunk = Buffer.alloc(1024 * 1024, 0x20);
      let sent = 0;
      const more = (): void => {
        while (sent < BIG_BYTES) {
          sent += chunk.length;
          if (!res.write(chunk)) return void res.once('drain', more);
        }
        res.end();
      };
      res.on('error', () => undefined);
      more();
    } else {
      res.statusCode = 404;
      res.end('not found');
    }
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return {
    origin: `https://127.0.0.1:${port}`,
    runFile,
    genomeJson,
    champion,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}
