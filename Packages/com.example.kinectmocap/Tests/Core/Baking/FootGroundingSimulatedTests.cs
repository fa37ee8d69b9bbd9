// Done-when for the feet: simulated takes (with the sensor's noise) baked with every filter preset
// put no foot under the floor, the contact lock holds planted feet still on walking, and it leaves
// every frame without a contact exactly as it was.
using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class FootGroundingSimulatedTests
    {
        private static SimulatedRecording Simulate(IMotion motion, double seconds, int seed, SensorNoiseModel noise = SensorNoiseModel.White)
        {
            var sensor = SensorSimulator.DefaultSensor(seed);
            // White noise by default: 1 cm at 2 m, ~1.6 cm at 2.5 m, the harder case for contacts.
            sensor.Settings.NoiseModel = noise;
            // Frame for frame with the truth: no drops, no timestamp jitter; the noise stays.
            sensor.Settings.DropRate = 0f;
            sensor.Settings.TimestampJitter = 0f;
            return new SensorSimulator(motion).Simulate(seconds, sensor);
        }

        private static BvhMotion Cmu(out AvatarDefinition avatar)
        {
            var doc = BvhReader.Read(SharedData.Require("bvh/cmu/131_01.bvh"), BvhDocument.CmuUnitScale);
            avatar = HumanoidNameMapper.CreateAvatar("cmu 131_01", doc.ToSkeleton());
            return new BvhMotion(doc, null, startAtOrigin: true, name: "131_01");
        }

        [TestCase(false, SensorNoiseModel.White)]
        [TestCase(true, SensorNoiseModel.White)]
        [TestCase(false, SensorNoiseModel.KinectV2)]
        [TestCase(true, SensorNoiseModel.KinectV2)]
        public void Cmu131ThroughTheSimulator_EveryPreset_PutsNoFootBelowTheFloor(bool ontoItself, SensorNoiseModel noise)
        {
            var motion = Cmu(out var cmuAvatar);
            var avatar = ontoItself ? cmuAvatar : Mannequin.Create();
            var run = Simulate(motion, motion.Duration, 11, noise);
            foreach (BodyFilterPreset preset in Enum.GetValues(typeof(BodyFilterPreset)))
                foreach (bool locked in new[] { false, true })
                {
                    var solved = ClipBaker.Solve(run.Recording, avatar, new BakeSettings { Filter = preset, FootLock = locked });
                    var m = FootMeasure.Of(solved, run, motion, -1f);
                    TestContext.WriteLine($"131_01 onto {(ontoItself ? "itself" : "the mannequin")}, {noise} noise, {preset}, lock {locked}: {m}");
                    Assert.That(m.FramesBelow, Is.EqualTo(0), $"{preset}, lock {locked}: {m}");
                    Assert.That(m.LowestHeight, Is.GreaterThanOrEqualTo(FootMeasure.Below));
                }
        }

        [Test]
        public void ProceduralClips_EveryPreset_PutNoFootBelowTheFloor()
        {
            foreach (var clip in new[] { ProceduralClip.WalkInPlace, ProceduralClip.Squat, ProceduralClip.Turn })
            {
                var motion = new ProceduralMotion(Mannequin.Create(), clip);
                var run = Simulate(motion, Math.Min(6.0, motion.Duration), 5);
                foreach (BodyFilterPreset preset in Enum.GetValues(typeof(BodyFilterPreset)))
                {
                    var solved = ClipBaker.Solve(run.Recording, Mannequin.Create(1.6f), new BakeSettings { Filter = preset });
                    var m = FootMeasure.Of(solved, run, motion, -1f);
                    Assert.That(m.FramesBelow, Is.EqualTo(0), $"{clip}, {preset}: {m}");
                }
            }
        }

        [Test]
        public void LivePipeline_EveryPreset_PutsNoFootBelowTheFloor()
        {
            // Live, the solver grounds each frame after the joint filter.
            var avatar = Mannequin.Create(1.6f);
            var rest = FootMeasure.RestHeights(avatar);
            foreach (var clip in new[] { ProceduralClip.WalkInPlace, ProceduralClip.Squat })
            {
                var take = Simulate(new ProceduralMotion(Mannequin.Create(), clip), 4.0, 9).Recording;
                foreach (BodyFilterPreset preset in Enum.GetValues(typeof(BodyFilterPreset)))
                {
                    var pipeline = new RetargetPipeline(avatar, null, BodyFilterSettings.FromPreset(preset));
                    var pose = new HumanoidPose();
                    float lowest = float.MaxValue;
                    foreach (var frame in take.Frames)
                    {
                        pipeline.Process(frame, pose);
                        lowest = Math.Min(lowest, FootMeasure.Height(b => pose.WorldPositions[(int)b], rest, avatar, -1));
                    }
                    Assert.That(lowest, Is.GreaterThanOrEqualTo(FootMeasure.Below), $"{clip}, live {preset}");
                    Assert.That(lowest, Is.LessThan(0.03f), $"{clip}, live {preset}: a foot reaches the floor");
                }
            }
        }

        [TestCase("walk")]
        [TestCase("cmu")]
        public void Walking_WithTheLock_SkatesUnderACentimetrePerContact(string which)
        {
            IMotion motion;
            AvatarDefinition avatar;
            if (which == "walk")
            {
                motion = new ProceduralMotion(Mannequin.Create(), ProceduralClip.WalkInPlace);
                avatar = Mannequin.Create(1.6f);
            }
            else
                motion = Cmu(out avatar);
            var run = Simulate(motion, Math.Min(9.0, motion.Duration), 11);
            var free = FootMeasure.Of(ClipBaker.Solve(run.Recording, avatar, new BakeSettings { FootLock = false }), run, motion, -1f);
            var locked = FootMeasure.Of(ClipBaker.Solve(run.Recording, avatar, new BakeSettings { FootLock = true }), run, motion, -1f);
            TestContext.WriteLine($"{which}, default preset: without lock {free}; with lock {locked}");
            Assert.That(locked.Contacts, Is.GreaterThanOrEqualTo(4));
            Assert.That(locked.MeanSkateMetres, Is.LessThanOrEqualTo(0.01), "mean skate per contact");
            Assert.That(locked.MaxSkateMetres, Is.LessThanOrEqualTo(0.03), "worst contact");
            Assert.That(locked.MeanSkateMetres, Is.LessThan(free.MeanSkateMetres / 4), "the lock removes most of the slide");
        }

        [TestCase(ProceduralClip.WalkInPlace)]
        [TestCase(ProceduralClip.Turn)]
        public void Lock_LeavesEveryFrameWithoutAContact_BitIdentical(ProceduralClip clip)
        {
            var motion = new ProceduralMotion(Mannequin.Create(), clip);
            var avatar = Mannequin.Create(1.6f);
            var take = Simulate(motion, 6.0, 21).Recording;
            // Two hops: the whole performer lifted off the floor by up to 25 cm for 12 frames each.
            foreach (int start in new[] { 50, 120 })
                for (int i = 0; i < 12; i++)
                {
                    float lift = 0.25f * MathF.Sin(MathF.PI * (i + 0.5f) / 12f);
                    var body = take.Frames[start + i].Bodies[0];
                    for (int k = 0; k < 25; k++)
                        body.Positions[k].Y += lift;
                }
            var settings = new BakeSettings { FootLock = false };
            var free = ClipBaker.Solve(take, avatar, settings);
            settings.FootLock = true;
            var locked = ClipBaker.Solve(take, avatar, settings);
            var solver = new RetargetSolver(avatar);
            var detector = new FootContacts(settings.FootContactHeightMetres, settings.FootContactSpeed);
            var left = detector.Detect(free.Poses, free.Times, solver, 0, settings.FootLockBlendFrames);
            var right = detector.Detect(free.Poses, free.Times, solver, 1, settings.FootLockBlendFrames);
            int without = 0, changed = 0;
            for (int i = 0; i < free.FrameCount; i++)
            {
                bool same = Same(free.Poses[i], locked.Poses[i]);
                if (!left[i] && !right[i])
                {
                    without++;
                    Assert.That(same, Is.True, $"frame {i} has no contact but the lock changed it");
                }
                else if (!same)
                    changed++;
            }
            TestContext.WriteLine($"{clip}: {without} frames without contact, {changed} of {free.FrameCount - without} with contact changed");
            Assert.That(without, Is.GreaterThan(0), "the take needs frames without contact for this test to mean anything");
            Assert.That(changed, Is.GreaterThan(0), "the lock did something");
            // Against the truth rather than the detector: at the top of each hop (the performer 20 cm or more
            // up, frames 4-7 of 12) both feet are in the air, and no frame there is touched.
            foreach (int start in new[] { 50, 120 })
                for (int i = 4; i <= 7; i++)
                    Assert.That(Same(free.Poses[start + i], locked.Poses[start + i]), Is.True, $"frame {start + i}, in the air, was changed by the lock");
        }

        private static bool Same(HumanoidPose a, HumanoidPose b)
        {
            if (!a.HipsPosition.Equals(b.HipsPosition))
                return false;
            for (int i = 0; i < HumanBones.Count; i++)
                if (!a.LocalRotations[i].Equals(b.LocalRotations[i]) || !a.WorldRotations[i].Equals(b.WorldRotations[i])
                    || !a.WorldPositions[i].Equals(b.WorldPositions[i]))
                    return false;
            return true;
        }
    }
}
