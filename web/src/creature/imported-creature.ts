/**
 * What `importGltf` answers, read with every field checked: the creature
 * file, the importer's report, the part shapes and rest pose for the
 * preview, and the task templates as ordinary task files. Also turns a
 * template into the task files an environment starts from. Pure, no DOM.
 */
import { parsePartShapes, type PartShape } from './part-shapes';
import { readTaskDefaults } from './task-file';
import type { LoadedTaskFiles } from './tasks';

/** The importer's figures about one import. */
export interface ImportReport {
  bones: number;
  weightedBones: number;
  parts: number;
  joints: number;
  hinges: number;
  skinned: boolean;
  unitScale: number;
  scaleReason: string;
  sizeM: number;
  massKg: number;
  vertices: number;
  warnings: string[];
}

/** The templates `importGltf` writes, in its order. */
export const TEMPLATE_KINDS = ['stand', 'stand-up', 'walk', 'turn', 'raise'] as const;
export type TemplateKind = (typeof TEMPLATE_KINDS)[number];
const isTemplateKind = (v: unknown): v is TemplateKind => TEMPLATE_KINDS.some((k) => k === v);

/** One generated task file. */
export interface TaskTemplateFile {
  kind: TemplateKind;
  name: string;
  json: string;
  /** The task file's `description`: what the template rewards, shown before Evolve. */
  description: string;
}

/** A finished import. */
export interface ImportedCreature {
  creatureJson: string;
  /** The creature's name (its file is `<name>.creature.json`). */
  name: string;
  report: ImportReport;
  shapes: PartShape[];
  /** 7 floats per part (x, y, z, qx, qy, qz, qw), the rest pose standing on y = 0. */
  restPoses: Float32Array;
  /** Metres the creature frame was raised to stand on the ground. */
  lift: number;
  /** File space → creature space: `p = rotation · (unitScale · p_file) + translation`. */
  transform: { unitScale: number; rotation: [number, number, number, number]; translation: [number, number, number] };
  templates: TaskTemplateFile[];
  raisePart: string;
  partNames: string[];
  /** The parts the templates treat as feet (detected, or the user's choice). */
  feet: string[];
  /** Mean leg length the templates scale from, m. */
  legMetres: number;
  /** Set when the body is far from the usual size of its kind; says which scale fixes it. */
  sizeWarning: string | null;
  /** The scale that warning offers. */
  suggestedScale: number | null;
  /**
   * The body detail the importer chose when no merge threshold was given:
   * the finest whose rig holds its rest pose (`null` when the user set one).
   */
  detail: ImportDetail | null;
}

/** Which merge threshold an import without one kept, and why. */
export interface ImportDetail {
  mergeThreshold: number;
  /** `false` when no threshold tried gave a rig that holds its rest pose. */
  holds: boolean;
  /** One line for the panel. */
  summary: string;
}

function parseDetail(v: unknown): ImportDetail | null {
  if (v === null || v === undefined) return null;
  if (!isObject(v)) throw new Error('import result: detail is not an object');
  return {
    mergeThreshold: num(v.mergeThreshold, 'detail.mergeThreshold'),
    holds: v.holds === true,
    summary: str(v.summary, 'detail.summary'),
  };
}

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);
const num = (v: unknown, what: string): number => {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`import result: ${what} is not a number`);
  return v;
};
const str = (v: unknown, what: string): string => {
  if (typeof v !== 'string') throw new Error(`import result: ${what} is not text`);
  return v;
};
const nums = (v: unknown, n: number, what: string): number[] => {
  if (!Array.isArray(v) || v.length !== n) throw new Error(`import result: ${what} is not ${n} numbers`);
  return v.map((x, i) => num(x, `${what}[${i}]`));
};

/** A creature name from the model's file name (`My Hero.glb` → `my-hero`). */
export function creatureNameFor(fileName: string): string {
  const stem = fileName.replace(/\.(glb|gltf)$/i, '');
  const name = stem
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 30)
    .replace(/-+$/, '');
  return name || 'imported';
}

/** Reads `importGltf`'s JSON text; throws an Error naming the first bad field. */
export function parseImportResult(text: string): ImportedCreature {
  const v: unknown = JSON.parse(text);
  if (!isObject(v) || !isObject(v.report)) throw new Error('import result: expected an object with a report');
  const creatureJson = str(v.creature, 'creature');
  const creature: unknown = JSON.parse(creatureJson);
  if (!isObject(creature) || !isObject(creature.source) || !isObject(creature.source.transform))
    throw new Error('import result: the creature names no source model');
  const src = creature.source;
  const tr = src.transform as Json;
  const r = v.report;
  const shapes = parsePartShapes(JSON.stringify(v.partShapes));
  const rest = v.restPoses;
  if (!Array.isArray(rest) || rest.length !== shapes.length * 7)
    throw new Error('import result: restPoses must be 7 numbers per part');
  const templates = Array.isArray(v.templates) ? v.templates : [];
  return {
    creatureJson,
    name: str(creature.name, 'creature.name'),
    report: {
      bones: num(r.bones, 'report.bones'),
      weightedBones: num(r.weightedBones, 'report.weightedBones'),
      parts: num(r.parts, 'report.parts'),
      joints: num(r.joints, 'report.joints'),
      hinges: num(r.hinges, 'report.hinges'),
      skinned: r.skinned === true,
      unitScale: num(r.unitScale, 'report.unitScale'),
      scaleReason: str(r.scaleReason, 'report.scaleReason'),
      sizeM: num(r.sizeM, 'report.sizeM'),
      massKg: num(r.massKg, 'report.massKg'),
      vertices: num(r.vertices, 'report.vertices'),
      warnings: Array.isArray(r.warnings) ? r.warnings.map((w, i) => str(w, `report.warnings[${i}]`)) : [],
    },
    shapes,
    restPoses: Float32Array.from(rest.map((x, i) => num(x, `restPoses[${i}]`))),
    lift: num(v.lift, 'lift'),
    transform: {
      unitScale: num(src.unit_scale, 'source.unit_scale'),
      rotation: nums(tr.rotation, 4, 'source.transform.rotation') as [number, number, number, number],
      translation: nums(tr.translation, 3, 'source.transform.translation') as [number, number, number],
    },
    templates: templates.map((t: unknown, i: number): TaskTemplateFile => {
      if (!isObject(t) || !isTemplateKind(t.kind)) throw new Error(`import result: templates[${i}] has no kind`);
      const json = str(t.json, `templates[${i}].json`);
      const task: unknown = JSON.parse(json);
      const description = isObject(task) && typeof task.description === 'string' ? task.description : '';
      return { kind: t.kind, name: str(t.name, `templates[${i}].name`), json, description };
    }),
    raisePart: str(v.raisePart, 'raisePart'),
    partNames: Array.isArray(v.partNames) ? v.partNames.map((n, i) => str(n, `partNames[${i}]`)) : [],
    feet: Array.isArray(v.feet) ? v.feet.map((n, i) => str(n, `feet[${i}]`)) : [],
    legMetres: typeof v.legMetres === 'number' ? num(v.legMetres, 'legMetres') : 0,
    sizeWarning: v.sizeWarning === null || v.sizeWarning === undefined ? null : str(v.sizeWarning, 'sizeWarning'),
    suggestedScale:
      v.suggestedScale === null || v.suggestedScale === undefined ? null : num(v.suggestedScale, 'suggestedScale'),
    detail: parseDetail(v.detail),
  };
}

/** The task files an environment starts from for one template of an imported creature. */
export function templateTaskFiles(c: ImportedCreature, t: TaskTemplateFile): LoadedTaskFiles {
  return {
    id: t.name,
    builtin: false,
    taskJson: t.json,
    creatureJson: c.creatureJson,
    defaults: readTaskDefaults(t.json, `${t.name}.task.json`),
  };
}
