// Plays a glTF export in three.js (GLTFLoader, AnimationMixer, the skin's bones) without a
// browser and prints, as one JSON object, every skin joint's world position at each frame:
//   node three_replay.mjs NODE_TOOLS_DIR FILE.glb|FILE.gltf FPS FRAMES
// -> {"duration": d, "joints": [names], "frames": [[[x, y, z] per joint] per frame],
//     "strokes": [[[x, y, z] per vertex] per sampled frame], "stroke_frames": [frame indices]}
// Frame k is at t = k / FPS, the times of `doodle bake --fps FPS`.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [, , toolsDir, file, fpsText, framesText] = process.argv;
if (!toolsDir || !file || !fpsText || !framesText) {
  console.error('usage: node three_replay.mjs NODE_TOOLS_DIR FILE FPS FRAMES');
  process.exit(2);
}
const threeDir = path.resolve(toolsDir, 'node_modules', 'three');
const THREE = await import(pathToFileURL(path.join(threeDir, 'build', 'three.module.js')).href);
const { GLTFLoader } = await import(pathToFileURL(path.join(threeDir, 'examples', 'jsm', 'loaders', 'GLTFLoader.js')).href);

const bytes = readFileSync(file);
// GLTFLoader.parse takes the .glb bytes, or the .gltf text (its data: URI buffer is fetched).
const data = file.toLowerCase().endsWith('.glb')
  ? bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength)
  : bytes.toString('utf8');
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(data, '', resolve, reject));

let skinned = null;
gltf.scene.traverse((object) => { if (object.isSkinnedMesh && !skinned) skinned = object; });
if (!skinned) throw new Error('no skinned mesh in the scene');
const bones = skinned.skeleton.bones;
if (gltf.animations.length !== 1) throw new Error(`expected one animation, found ${gltf.animations.length}`);
const clip = gltf.animations[0];

const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;  // t = duration shows the last key, not the first again
action.play();

const fps = Number(fpsText);
const frameCount = Number(framesText);
const strokeEvery = Math.max(1, Math.floor(frameCount / 12));
const world = new THREE.Vector3();
const frames = [];
const strokes = [];
const strokeFrames = [];
const position = skinned.geometry.attributes.position;
const round = (v) => Math.round(v * 1e7) / 1e7;
for (let k = 0; k < frameCount; ++k) {
  mixer.setTime(Math.min(k / fps, clip.duration));
  gltf.scene.updateMatrixWorld(true);
  frames.push(bones.map((bone) => bone.getWorldPosition(world).toArray().map(round)));
  if (k % strokeEvery === 0 || k === frameCount - 1) {
    // The first primitive's vertices as the GPU would skin them.
    skinned.skeleton.update();
    const vertices = [];
    for (let v = 0; v < position.count; ++v) {
      skinned.getVertexPosition(v, world);
      world.applyMatrix4(skinned.matrixWorld);
      vertices.push(world.toArray().map(round));
    }
    strokes.push(vertices);
    strokeFrames.push(k);
  }
}
console.log(JSON.stringify({
  duration: clip.duration,
  joints: bones.map((bone) => bone.name),
  frames,
  strokes,
  stroke_frames: strokeFrames,
}));
