// Weighted fusion against the ideal: two simulated sensors with known white noise (1.5 cm per axis, Inferred ×3;
// equal from every side, or growing side-on and from behind), 90° and 180° apart, on seven clips and two seeds;
// the ideal is inverse-variance fusion of the very same measurements with the simulator's known noise and the
// true left/right labels. The default (MeasureNoise: each sensor's noise measured per view on its recorded
// frames) is within 1.05x of it; the fixed view rule is 1.1-1.35x with equal noise.
using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class FusionIdealTests
    {
        private const float Sigma = 0.015f;
        private const float InferredScale = 3f;

        private static FusionScenario Scenario(ProceduralClip clip, bool beside, int seed, float side = 1f, float back = 1f, float distanceExponent = 0f)
        {
            var motion = new ProceduralMotion(Mannequin.Create(), clip);
            var a = new SimulatedSensor(0, RigidPose.Identity, seed);
            var b = new SimulatedSensor(1, beside ? FusionScenario.Beside : FusionScenario.Behind, seed + 1) { PhaseTicks = 166_667 };
            foreach (var s in new[] { a, b })
            {
                s.Settings.NoiseModel = SensorNoiseModel.White;
                s.Settings.NoiseSigma = Sigma;
                // 0: the same σ at every depth; 2: σ ∝ d² about the performer's 2.5 m, as the simulator's default and evaluate.
                s.Settings.NoiseDistanceExponent = distanceExponent;
                s.Settings.NoiseReferenceDistance = 2.5f;
                s.Settings.InferredNoiseScale = InferredScale;
                s.Settings.SideNoiseScale = side;
                s.Settings.BackNoiseScale = back;
            }
            return new FusionScenario(motion, 12, new[] { a, b });
        }

        /// <summary>Limb error of the oracle (<see cref="IdealFusion"/>): each sensor's frame nearest the instant (the
        /// clocks agree), moved into the reference space, labelled as the truth is, and averaged per joint with weights 1/σ²
        /// from each sensor's own noise settings (its view factors included).</summary>
        private static double Ideal(FusionScenario scenario)
        {
            var noise = new List<KinectV2SensorSettings>();
            foreach (var s in scenario.Sensors)
                noise.Add(s.Settings);
            var ideal = IdealFusion.Fuse(scenario.Truth.Truth, scenario.Recordings(), scenario.Poses(), null, noise, FrameRate.Kinect30);
            return scenario.FusedError(ideal, out _);
        }

        /// <summary>Frames whose fused left hand lies nearer the truth's right hand than its left.</summary>
        private static int Flips(FusionScenario scenario, BodyRecording fused)
        {
            int flips = 0;
            foreach (var frame in fused.Frames)
            {
                var truth = scenario.TruthAt(frame.Timestamp);
                if (truth == null || frame.BodyCount == 0)
                    continue;
                var left = frame.Bodies[0].Positions[(int)KinectV2Joint.HandLeft];
                if (Vector3.Distance(left, truth.Positions[(int)KinectV2Joint.HandLeft]) >= Vector3.Distance(left, truth.Positions[(int)KinectV2Joint.HandRight]))
                    flips++;
            }
            return flips;
        }

        /// <summary>The issue's second case: noise ×2 side-on and ×3 from behind (and ×2 / ×2). The default, measured
        /// weights filed by view, is within 1.05× of the ideal (0.99–1.04× measured, 2026-12-18); the view rule
        /// (MeasureNoise false) stays within 1.1× (it is the right shape of prior here). Measured weights without the
        /// view bins were 1.13–1.20× on the turn: the noise changes with the view as the person turns, faster than
        /// the 0.7 s they averaged over.</summary>
        [TestCase(ProceduralClip.Turn, false, 3f)]
        [TestCase(ProceduralClip.Turn, true, 3f)]
        [TestCase(ProceduralClip.Turn, false, 2f)]
        [TestCase(ProceduralClip.Hop, false, 3f)]
        [TestCase(ProceduralClip.Wave, true, 3f)]
        [TestCase(ProceduralClip.Squat, true, 3f)]
        [TestCase(ProceduralClip.ArmCircles, false, 2f)]
        [TestCase(ProceduralClip.Kick, false, 3f)]
        public void ViewDependentNoise_DefaultWithinFivePercentOfTheIdeal_ViewRuleWithinTen(ProceduralClip clip, bool beside, float back)
        {
            foreach (int seed in new[] { 5, 17 })
            {
                var scenario = Scenario(clip, beside, seed, 2f, back);
                double ideal = Ideal(scenario);
                var measured = RecordingFusion.Run(scenario.Recordings(), scenario.Poses(), null, FusionPolicy.Weighted, null, 0);
                var viewRule = RecordingFusion.Run(scenario.Recordings(), scenario.Poses(), null, FusionPolicy.Weighted, new FusionSettings { MeasureNoise = false }, 0);
                double fused = scenario.FusedError(measured.Recording, out _), rule = scenario.FusedError(viewRule.Recording, out _);
                double better = Math.Min(scenario.SingleError(0), scenario.SingleError(1));
                TestContext.WriteLine($"{clip} {(beside ? "90°" : "180°")} seed {seed}, noise x2 side, x{back} back: default {fused:0.000}° (x{fused / ideal:0.000} the ideal " +
                                      $"{ideal:0.000}°, x{fused / better:0.000} the better sensor), view rule {rule:0.000}° (x{rule / ideal:0.000})");
                Assert.That(fused, Is.LessThanOrEqualTo(1.05 * ideal), $"seed {seed}");
                Assert.That(fused, Is.LessThan(better), $"seed {seed}");
                Assert.That(Flips(scenario, measured.Recording), Is.EqualTo(0), $"seed {seed}");
                if (back == 3f)
                {
                    Assert.That(rule, Is.LessThanOrEqualTo(1.1 * ideal), $"seed {seed}, view rule");
                    Assert.That(rule, Is.LessThan(better), $"seed {seed}, view rule");
                    Assert.That(Flips(scenario, viewRule.Recording), Is.EqualTo(0), $"seed {seed}, view rule");
                }
            }
        }

        /// <summary>Equal noise, the same at every depth: the default is within 1.05× of the ideal (0.99–1.04× measured;
        /// it weighs each joint by its own distance, as far as the noise is measured to grow with it) and at most
        /// 0.75× the better single sensor (0.54–0.69×); the view rule is 1.10–1.36× here (it weighs an equally noisy
        /// side view at 0.6 and a back view at 0.3), asserted above 1.07× so the comparison keeps its point.</summary>
        [TestCase(ProceduralClip.Turn, true)]
        [TestCase(ProceduralClip.Turn, false)]
        [TestCase(ProceduralClip.Hop, true)]
        [TestCase(ProceduralClip.Hop, false)]
        [TestCase(ProceduralClip.Wave, true)]
        [TestCase(ProceduralClip.Wave, false)]
        [TestCase(ProceduralClip.Squat, true)]
        [TestCase(ProceduralClip.Squat, false)]
        [TestCase(ProceduralClip.Kick, true)]
        [TestCase(ProceduralClip.Kick, false)]
        [TestCase(ProceduralClip.WalkInPlace, true)]
        [TestCase(ProceduralClip.ArmCircles, false)]
        public void Default_EqualNoise_WithinFivePercentOfTheIdeal_AndAtMost75PercentOfTheBetterSensor(ProceduralClip clip, bool beside)
        {
            foreach (int seed in new[] { 5, 17 })
                AssertEqualNoiseTargets(Scenario(clip, beside, seed), $"{clip} {(beside ? "90°" : "180°")} seed {seed}");
        }

        /// <summary>Equal noise growing with distance (σ ∝ d², the simulator's default and evaluate's): each joint
        /// weighed at its own distance matters here, a body is a metre deep (0.98–1.03× the ideal measured; weighing
        /// the whole body at its hips' distance, the squat at 180° was 1.09–1.11×).</summary>
        [TestCase(ProceduralClip.Squat, false)]
        [TestCase(ProceduralClip.Squat, true)]
        [TestCase(ProceduralClip.Hop, true)]
        [TestCase(ProceduralClip.Turn, false)]
        public void Default_EqualNoiseGrowingWithDistance_WithinFivePercentOfTheIdeal_AndAtMost75PercentOfTheBetterSensor(ProceduralClip clip, bool beside)
        {
            foreach (int seed in new[] { 5, 17 })
                AssertEqualNoiseTargets(Scenario(clip, beside, seed, 1f, 1f, 2f), $"{clip} {(beside ? "90°" : "180°")} seed {seed}, σ ∝ d²");
        }

        private static void AssertEqualNoiseTargets(FusionScenario scenario, string what)
        {
            var run = RecordingFusion.Run(scenario.Recordings(), scenario.Poses(), null, FusionPolicy.Weighted, null, 0);
            var viewRule = RecordingFusion.Run(scenario.Recordings(), scenario.Poses(), null, FusionPolicy.Weighted, new FusionSettings { MeasureNoise = false }, 0);
            double fused = scenario.FusedError(run.Recording, out _), rule = scenario.FusedError(viewRule.Recording, out _);
            double a = scenario.SingleError(0), b = scenario.SingleError(1), ideal = Ideal(scenario);
            double better = Math.Min(a, b);
            TestContext.WriteLine($"{what}: fused {fused:0.000}°, ideal {ideal:0.000}° " +
                                  $"(x{fused / ideal:0.000}), A {a:0.000}°, B {b:0.000}° (x{fused / better:0.000} the better), view rule x{rule / ideal:0.000}");
            Assert.That(fused, Is.LessThanOrEqualTo(1.05 * ideal), what);
            Assert.That(fused, Is.LessThanOrEqualTo(0.75 * better), what);
            Assert.That(Flips(scenario, run.Recording), Is.EqualTo(0), $"{what}: the fused left hand is the truth's left hand");
            Assert.That(rule, Is.GreaterThan(1.07 * ideal), $"{what}: the view rule, for comparison");
        }
    }
}
