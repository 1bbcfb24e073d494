// Samples hand-made glTF samplers with three.js r187's GLTFLoader, for
// tests/conformance/gltf_interpolant_test.cpp. Request:
//   { channels: [{ path, interpolation, times, values, samples: [t, ...] }], mixerTimes: [t, ...] }
// (path/interpolation/times/values as lib/gltf_build.mjs takes them). The glTF is built
// in memory and loaded with GLTFLoader.parse, so the tracks carry GLTFLoader's own
// interpolants (GLTFCubicSplineInterpolant, GLTFCubicSplineQuaternionInterpolant) and
// its STEP/LINEAR mapping. Response:
//   { channels: [{ interpolant: [[...] per sample], mixer: [[...] per mixerTime] }] }
// `interpolant` comes from track.createInterpolant(Float64Array) evaluated at each sample
// time (no float32 rounding of results, as inside a mixer); `mixer` is the node's property
// after AnimationMixer.setTime with the whole clip playing (lib/mixer_sample.mjs).
import { serve, plain } from './lib/harness.mjs';
import { buildAnimationGltf } from './lib/gltf_build.mjs';
import { loadGltf } from './lib/three_node.mjs';
import { PROPERTY_OF_PATH, sampleClip } from './lib/mixer_sample.mjs';

function trackOfChannel(clip, index) {
    const prefix = `n${index}.`;
    const track = clip.tracks.find((candidate) => candidate.name.startsWith(prefix));
    if (!track) throw new Error(`GLTFLoader made no track for channel ${index} (tracks: ${clip.tracks.map((t) => t.name)})`);
    return track;
}

serve(async (request) => {
    const channels = request.channels;
    const gltf = await loadGltf(buildAnimationGltf(channels));
    if (gltf.animations.length !== 1) throw new Error(`expected 1 clip, GLTFLoader made ${gltf.animations.length}`);
    const clip = gltf.animations[0];

    const interpolantSamples = channels.map((channel, i) => {
        const track = trackOfChannel(clip, i);
        const size = channel.path === 'rotation' ? 4 : 3;
        const interpolant = track.createInterpolant(new Float64Array(size));
        return channel.samples.map((t) => plain(interpolant.evaluate(t)));
    });

    const objects = channels.map((channel, i) => {
        const object = gltf.scene.getObjectByName(`n${i}`);
        if (!object) throw new Error(`GLTFLoader made no object n${i}`);
        return object[PROPERTY_OF_PATH[channel.path]];
    });
    const mixerSamples = sampleClip(gltf.scene, clip, request.mixerTimes ?? [],
        () => objects.map((property) => property.toArray()));

    return {
        duration: clip.duration,
        channels: channels.map((_, i) => ({
            interpolant: interpolantSamples[i],
            mixer: mixerSamples.map((sample) => sample[i]),
        })),
    };
});
