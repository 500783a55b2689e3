// Reader of MotionPyramid trajectory files (versions 1 and 2, docs/trajectory-format.md) in the
// browser. Every error names the file and what was expected, like engine/trajectory.cpp.

const MAGIC = 'MPYRTRAJ';
const FNV_BASIS = 0xcbf29ce484222325n;
// Version-1 files written before the checksum fix used the basis with its last decimal digit dropped.
const LEGACY_V1_BASIS = 1469598103934665603n;
const FNV_PRIME = 0x100000001b3n;
const MASK = 0xffffffffffffffffn;
export const GEOM_TYPES = ['plane', 'sphere', 'capsule', 'box'];

export class TrajectoryError extends Error {}

// FNV-1a 64 over bytes, split in 32-bit halves: BigInt per byte would take seconds on large files.
function fnv1a64(bytes, basis) {
  let hi = Number((basis >> 32n) & 0xffffffffn), lo = Number(basis & 0xffffffffn);
  for (let i = 0; i < bytes.length; i++) {
    lo = (lo ^ bytes[i]) >>> 0;
    // (hi:lo) * 0x100000001b3 = (hi:lo) * 0x1b3 + (lo << 40)
    const loMul = lo * 0x1b3;
    const carry = Math.floor(loMul / 0x100000000);
    const newLo = loMul >>> 0;
    const newHi = (Math.imul(hi, 0x1b3) + carry + ((lo << 8) >>> 0)) >>> 0;
    hi = newHi;
    lo = newLo;
  }
  return (BigInt(hi) << 32n) | BigInt(lo);
}

// For tests: the reference BigInt version of the same hash.
export function fnv1a64Slow(bytes, basis = FNV_BASIS) {
  let h = basis;
  for (const b of bytes) h = ((h ^ BigInt(b)) * FNV_PRIME) & MASK;
  return h;
}

export function parseTrajectory(buffer, name) {
  const bytes = new Uint8Array(buffer);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = String.fromCharCode(...bytes.subarray(0, 8));
  if (bytes.length < 8 || magic !== MAGIC) {
    throw new TrajectoryError(`${name}: not a MotionPyramid trajectory file (bad magic: expected "${MAGIC}")`);
  }
  if (bytes.length < 20) throw new TrajectoryError(`${name}: trajectory file is truncated (${bytes.length} bytes)`);
  const version = view.getUint32(8, true);
  const end = bytes.length - 8;
  const stored = view.getBigUint64(end, true);
  const content = bytes.subarray(0, end);
  const ok = fnv1a64(content, FNV_BASIS) === stored || (version === 1 && fnv1a64(content, LEGACY_V1_BASIS) === stored);
  if (!ok) throw new TrajectoryError(`${name}: trajectory checksum mismatch (file corrupt or truncated)`);
  if (version !== 1 && version !== 2) {
    throw new TrajectoryError(`${name}: trajectory version ${version}, expected 1 or 2`);
  }
  const prefix = `${name}: version ${version} trajectory`;
  let at = 12;
  const need = (n, what) => {
    if (n > end - at) {
      throw new TrajectoryError(`${prefix} is truncated (reading ${what} at byte ${at}: ${n} bytes expected, ${end - at} left)`);
    }
  };
  const u8 = (what) => { need(1, what); return bytes[at++]; };
  const u16 = (what) => { need(2, what); const v = view.getUint16(at, true); at += 2; return v; };
  const u32 = (what) => { need(4, what); const v = view.getUint32(at, true); at += 4; return v; };
  const i32 = (what) => { need(4, what); const v = view.getInt32(at, true); at += 4; return v; };
  const f64 = (what) => { need(8, what); const v = view.getFloat64(at, true); at += 8; return v; };
  const str = (what) => {
    const n = u16(`${what} length`);
    need(n, what);
    const s = new TextDecoder().decode(bytes.subarray(at, at + n));
    at += n;
    return s;
  };
  const floats = (count, what) => {
    need(count * 4, what);
    const out = new Float32Array(count);
    for (let i = 0; i < count; i++) out[i] = view.getFloat32(at + 4 * i, true);
    at += count * 4;
    return out;
  };
  const vec = (n, what) => Array.from(floats(n, what));
  const fail = (problem) => { throw new TrajectoryError(`${prefix}: ${problem}`); };
  const type = (code, what, allowPlane) => {
    if (code > 3 || (!allowPlane && code === 0)) fail(`${what} type ${code}, expected ${allowPlane ? '0..3' : '1..3'} (plane, sphere, capsule, box)`);
    return GEOM_TYPES[code];
  };

  const bodyCount = u32('body count'), geomCount = u32('geom count');
  const envCount = u32('env count'), frameCount = u32('frame count');
  const frameDt = f64('frame dt');
  if (!(frameDt >= 0)) fail(`frame dt ${frameDt}, expected >= 0`);
  const bodies = [];
  for (let b = 0; b < bodyCount; b++) bodies.push({ name: str('body name'), parent: i32('body parent') });
  bodies.forEach((b, i) => { if (b.parent < -1 || b.parent >= i) fail(`body ${i} has parent ${b.parent}, expected -1..${i - 1}`); });
  const geoms = [];
  for (let g = 0; g < geomCount; g++) {
    const geomName = str('geom name');
    const body = i32('geom body');
    if (body < 0 || body >= bodyCount) fail(`geom '${geomName}' is on body ${body}, expected 0..${bodyCount - 1}`);
    const t = type(u8('geom type'), `geom '${geomName}'`, true);
    geoms.push({ name: geomName, body, type: t, size: vec(3, 'geom size'), pos: vec(3, 'geom pos'), quat: vec(4, 'geom quat'), rgba: vec(4, 'geom rgba') });
  }
  const poseCount = frameCount * envCount * bodyCount * 7;
  if (version === 1 && end - at !== poseCount * 4) {
    throw new TrajectoryError(`${name}: trajectory pose block has ${end - at} bytes, expected ${poseCount * 4}`);
  }
  const traj = {
    name, version, frameDt, envCount, frameCount, bodies, geoms, poses: floats(poseCount, 'poses'),
    label: '', envLabels: [], objects: [], channels: [], references: [],
  };
  if (version === 2) {
    traj.label = str('trajectory label');
    const labelCount = u32('env label count');
    if (labelCount !== 0 && labelCount !== envCount) fail(`env label count ${labelCount}, expected 0 or the env count ${envCount}`);
    for (let e = 0; e < labelCount; e++) traj.envLabels.push(str('env label'));
    const objectCount = u32('object count');
    for (let o = 0; o < objectCount; o++) {
      const objectName = str('object name');
      const t = type(u8('object type'), `object '${objectName}'`, false);
      traj.objects.push({ name: objectName, type: t, size: vec(3, 'object size'), rgba: vec(4, 'object rgba'),
        poses: floats(frameCount * envCount * 7, `object '${objectName}' poses`) });
    }
    const channelCount = u32('channel count');
    for (let c = 0; c < channelCount; c++) {
      const channelName = str('channel name');
      traj.channels.push({ name: channelName, values: floats(frameCount * envCount, `channel '${channelName}' values`) });
    }
    const referenceCount = u32('reference count');
    for (let r = 0; r < referenceCount; r++) {
      const referenceName = str('reference name');
      traj.references.push({ name: referenceName, poses: floats(poseCount, `reference '${referenceName}' poses`) });
    }
    if (at !== end) fail(`${end - at} unexpected bytes after the last reference (expected the checksum)`);
  }
  if (frameCount === 0) fail('no frames to show');
  return traj;
}

// Offset of body `b` of env `e` at frame `f` in a pose array laid out [frame][env][body][7].
export function poseOffset(traj, f, e, b) {
  return ((f * traj.envCount + e) * traj.bodies.length + b) * 7;
}
