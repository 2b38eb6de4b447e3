// The Preprocessing kernels on shapes with known answers: the binomial
// kernel; labelling against a brute-force flood fill on random masks; the
// sigma-shaped edge of thesis Fig. 7.6 (dilation closes the gap, erosion
// keeps it closed, the tail stays) and the thin loop of Fig. 7.7 (erosion
// does not wipe it); holes enclosed by the face and not the background; the
// filler on a plane (exact) and a sphere (better than linear filling, within
// a stated bound); bad sizes refused; the mouth's unreliable pixels (low
// modulation, depth continuing the lips) removed inside the region only;
// the rows' binomial filter against its definition on random masks.
#include "AbsoluteOrientation.h"
#include "ArticulateTestCheck.h"
#include "HoleFilling.h"
#include "LipstickSearch.h"
#include "MouthInterior.h"
#include "RegionLabelling.h"
#include "StripeSmoothing.h"
#include "vtkHoleFillFilter.h"
#include "vtkNew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace articulate;

namespace
{
// Flood-fill labels in order of first pixel (the reference).
std::vector<int> FloodLabels(const std::vector<std::uint8_t>& inside, int w, int h)
{
  std::vector<int> label(inside.size(), 0);
  int next = 0;
  for (std::size_t s = 0; s < inside.size(); ++s)
  {
    if (!inside[s] || label[s])
    {
      continue;
    }
    label[s] = ++next;
    std::vector<std::size_t> stack{ s };
    while (!stack.empty())
    {
      const std::size_t k = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(k % w), j = static_cast<int>(k / w);
      const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h)
        {
          const std::size_t t = static_cast<std::size_t>(q[1]) * w + q[0];
          if (inside[t] && !label[t])
          {
            label[t] = next;
            stack.push_back(t);
          }
        }
      }
    }
  }
  return label;
}

int CountRegions(const std::vector<std::uint8_t>& edges, int w, int h)
{
  std::vector<std::uint8_t> inside(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    inside[k] = !edges[k];
  }
  std::vector<long> areas;
  LabelRegions(inside, w, h, &areas);
  return static_cast<int>(areas.size()) - 1;
}
} // namespace

int TestPreprocessingKernels(int, char*[])
{
  int failures = 0;
  const auto k5 = BinomialKernel(5);
  ARTICULATE_CHECK(failures, k5.size() == 5 && std::abs(k5[0] - 1.0 / 16) < 1e-15 && std::abs(k5[2] - 6.0 / 16) < 1e-15,
    "binomial 5");

  // Labelling = flood fill, on random masks of several densities.
  std::mt19937 random(5);
  for (double density : { 0.3, 0.5, 0.6, 0.8 })
  {
    const int w = 97, h = 61;
    std::bernoulli_distribution coin(density);
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h);
    for (auto& m : mask)
    {
      m = coin(random);
    }
    std::vector<long> areas;
    const auto ours = LabelRegions(mask, w, h, &areas);
    const auto truth = FloodLabels(mask, w, h);
    long total = 0;
    std::vector<long> truthAreas(static_cast<std::size_t>(*std::max_element(truth.begin(), truth.end())) + 1, 0);
    for (int l : truth)
    {
      truthAreas[static_cast<std::size_t>(l)] += l > 0;
    }
    for (std::size_t l = 1; l < areas.size(); ++l)
    {
      total += areas[l];
    }
    ARTICULATE_CHECK(failures, ours == truth && total == std::count(mask.begin(), mask.end(), 1) &&
        areas == truthAreas,
      "labels or areas differ from the flood fill at density " << density);
  }

  // Fig. 7.6: a ring with a one-pixel gap and a tail.
  {
    const int w = 40, h = 40;
    std::vector<std::uint8_t> edge(static_cast<std::size_t>(w) * h, 0);
    for (int a = 0; a < 720; ++a)
    {
      const double t = a * 3.14159265358979 / 360;
      const int i = static_cast<int>(std::lround(20 + 9 * std::cos(t))), j = static_cast<int>(std::lround(20 + 9 * std::sin(t)));
      if (!(i == 29 && std::abs(j - 20) <= 0)) // the gap, at the right
      {
        edge[static_cast<std::size_t>(j) * w + i] = 1;
      }
    }
    for (int j = 20; j >= 3; --j)
    {
      edge[static_cast<std::size_t>(j) * w + 11] = 1; // the tail, down from the left side
    }
    edge[static_cast<std::size_t>(20) * w + 29] = 0;
    ARTICULATE_CHECK(failures, CountRegions(edge, w, h) == 1, "the gap leaves the ring open");
    const auto dilated = DilateEdges(edge, w, h, 5, 1);
    auto eroded = ErodeEdges(dilated, w, h, 5, 2);
    long thin = 0, thick = 0, tail = 0;
    for (std::size_t k = 0; k < eroded.size(); ++k)
    {
      thick += dilated[k];
      thin += eroded[k];
      eroded[k] = eroded[k] || edge[k];
    }
    for (int j = 20; j >= 3; --j)
    {
      tail += eroded[static_cast<std::size_t>(j) * w + 11];
    }
    std::printf("sigma: %ld edge pixels dilated, %ld eroded; regions after %d\n", thick, thin, CountRegions(eroded, w, h));
    ARTICULATE_CHECK(failures, CountRegions(eroded, w, h) == 2, "the gap is not closed");
    ARTICULATE_CHECK(failures, tail == 18, "the tail lost " << 18 - tail << " pixels");
    ARTICULATE_CHECK(failures, thin < 0.7 * thick, "erosion did not thin the edges: " << thin << " of " << thick);
  }
  // Fig. 7.7: a thin loop is not wiped by erosion, however many passes, and
  // a filled blob shrinks but does not vanish.
  {
    const int w = 30, h = 30;
    std::vector<std::uint8_t> loop(static_cast<std::size_t>(w) * h, 0), blob = loop;
    for (int a = 0; a < 720; ++a)
    {
      const double t = a * 3.14159265358979 / 360;
      loop[static_cast<std::size_t>(std::lround(15 + 5 * std::sin(t))) * w + std::lround(15 + 5 * std::cos(t))] = 1;
    }
    for (int j = 10; j < 20; ++j)
      for (int i = 10; i < 20; ++i)
        blob[static_cast<std::size_t>(j) * w + i] = 1;
    const auto loopAfter = ErodeEdges(loop, w, h, 5, 6);
    const auto blobAfter = ErodeEdges(blob, w, h, 5, 20);
    const long blobLeft = std::count(blobAfter.begin(), blobAfter.end(), 1);
    ARTICULATE_CHECK(failures, CountRegions(loopAfter, w, h) == 2 && CountRegions(loop, w, h) == 2,
      "the loop degenerated");
    ARTICULATE_CHECK(failures, blobLeft >= 1 && blobLeft < 100, blobLeft << " blob pixels left");
  }

  // Holes: enclosed invalid regions, not the background; up to a size.
  {
    const int w = 30, h = 20;
    std::vector<std::uint8_t> valid(static_cast<std::size_t>(w) * h, 0);
    for (int j = 3; j < 17; ++j)
      for (int i = 3; i < 27; ++i)
        valid[static_cast<std::size_t>(j) * w + i] = !(i >= 8 && i < 11 && j >= 8 && j < 12) && !(i >= 18 && i < 24 && j >= 6 && j < 14);
    const auto all = FindHoles(valid, w, h, 0), small = FindHoles(valid, w, h, 20);
    ARTICULATE_CHECK(failures, std::count(all.begin(), all.end(), 1) == 12 + 48 && std::count(small.begin(), small.end(), 1) == 12 &&
        !all[0], "holes: " << std::count(all.begin(), all.end(), 1) << ", small " << std::count(small.begin(), small.end(), 1));
  }

  // Filling a plane is exact; a sphere is continued better than linearly.
  {
    const int w = 80, h = 60;
    std::vector<float> x(static_cast<std::size_t>(w) * h), y(x.size()), plane(x.size()), sphere(x.size());
    std::vector<std::uint8_t> valid(x.size(), 1), hole(x.size(), 0);
    const double radius = 70.0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        x[k] = static_cast<float>(i);
        y[k] = static_cast<float>(j);
        plane[k] = static_cast<float>(400 + 0.3 * i - 0.7 * j);
        sphere[k] = static_cast<float>(std::sqrt(radius * radius - (i - 40.0) * (i - 40.0) - (j - 30.0) * (j - 30.0)));
        const double di = i - 52.0, dj = j - 24.0;
        if (di * di + dj * dj <= 8.0 * 8.0)
        {
          valid[k] = 0;
          hole[k] = 1;
        }
      }
    const auto truePlane = plane, trueSphere = sphere;
    for (std::size_t k = 0; k < x.size(); ++k)
    {
      if (hole[k])
      {
        plane[k] = sphere[k] = 0.0f;
      }
    }
    auto linear = sphere;
    std::vector<std::uint8_t> filled;
    auto longer = sphere;
    HoleFillOptions thesis; // the thesis's filling: derivative smoothing, no border refilled
    thesis.Method = HoleFillMethod::DerivativeSmoothing;
    thesis.BorderWidth = 0;
    const long n = FillHoles({ &plane, &sphere }, valid, hole, w, h, thesis, &filled);
    HoleFillOptions forty = thesis;
    forty.Iterations = 40;
    FillHoles({ &longer }, valid, hole, w, h, forty);
    HoleFillOptions none = thesis;
    none.Iterations = 0;
    FillHoles({ &linear }, valid, hole, w, h, none);
    double planeWorst = 0, sphereWorst = 0, linearWorst = 0, longerWorst = 0, changed = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
    {
      if (hole[k])
      {
        planeWorst = std::max(planeWorst, static_cast<double>(std::abs(plane[k] - truePlane[k])));
        sphereWorst = std::max(sphereWorst, static_cast<double>(std::abs(sphere[k] - trueSphere[k])));
        linearWorst = std::max(linearWorst, static_cast<double>(std::abs(linear[k] - trueSphere[k])));
        longerWorst = std::max(longerWorst, static_cast<double>(std::abs(longer[k] - trueSphere[k])));
      }
      else
      {
        changed += sphere[k] != trueSphere[k] || plane[k] != truePlane[k];
      }
    }
    std::printf("filled %ld pixels: plane within %.2g mm; sphere (r 70 mm, hole r 8 px) within %.3f mm (40 "
                "iterations: %.3f), linear filling %.3f mm\n", n, planeWorst, sphereWorst, longerWorst, linearWorst);
    ARTICULATE_CHECK(failures, n == std::count(hole.begin(), hole.end(), 1) && changed == 0, n << " filled, " << changed << " others changed");
    ARTICULATE_CHECK(failures, planeWorst < 1e-3, "plane " << planeWorst);
    // The bound: with the thesis's 9 taps and 10 iterations the filling is a
    // third of linear filling's error on this sphere (0.17 against 0.61 mm);
    // it converges on the sphere with more (0.003 mm after 40).
    ARTICULATE_CHECK(failures, sphereWorst < 0.35 * linearWorst && sphereWorst < 0.2 && longerWorst < 0.01,
      "sphere " << sphereWorst << " (40 iterations " << longerWorst << ") against linear " << linearWorst);

    // The biharmonic filling: a surface of zero curvature energy's gradient
    // (biharmonic) and, with tension, harmonic too, is reproduced exactly;
    // the sphere closer than the thesis's filling.
    {
      HoleFillOptions exact; // every valid pixel fixed: the stencils alone
      exact.Method = HoleFillMethod::Biharmonic;
      exact.BorderWidth = 0;
      exact.Biharmonic.SoftBorderWidth = 0;
      HoleFillOptions curvatureOnly = exact;
      curvatureOnly.Biharmonic.Tension = 0.0;
      // (x^3 - 3 x y^2) is harmonic and biharmonic, (x^3 + x y^2) only biharmonic.
      std::vector<float> harmonic(x.size()), biharmonic(x.size());
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        const double u = (x[k] - 52.0) / 10.0, v = (y[k] - 24.0) / 10.0;
        harmonic[k] = static_cast<float>(300 + 5 * (u * u * u - 3 * u * v * v));
        biharmonic[k] = static_cast<float>(300 + 5 * (u * u * u + u * v * v));
      }
      const auto trueHarmonic = harmonic, trueBiharmonic = biharmonic;
      auto bentSphere = trueSphere;
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        if (hole[k])
        {
          harmonic[k] = biharmonic[k] = bentSphere[k] = 0.0f;
        }
      }
      auto tensedSphere = bentSphere;
      const long filledHarmonic = FillHoles({ &harmonic, &tensedSphere }, valid, hole, w, h, exact);
      FillHoles({ &biharmonic, &bentSphere }, valid, hole, w, h, curvatureOnly);
      double harmonicWorst = 0, biharmonicWorst = 0, bentWorst = 0, tensedWorst = 0;
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        if (hole[k])
        {
          harmonicWorst = std::max(harmonicWorst, static_cast<double>(std::abs(harmonic[k] - trueHarmonic[k])));
          biharmonicWorst = std::max(biharmonicWorst, static_cast<double>(std::abs(biharmonic[k] - trueBiharmonic[k])));
          bentWorst = std::max(bentWorst, static_cast<double>(std::abs(bentSphere[k] - trueSphere[k])));
          tensedWorst = std::max(tensedWorst, static_cast<double>(std::abs(tensedSphere[k] - trueSphere[k])));
        }
      }
      // The tension flattens a smooth sphere (the price of spanning narrow
      // noisy holes flat); printed, and bounded by the linear filling.
      std::printf("biharmonic filling: harmonic cubic within %.2g mm, biharmonic cubic (no tension) within %.2g mm, "
                  "sphere within %.3f mm without tension, %.3f with the default (thesis %.3f, linear %.3f)\n",
        harmonicWorst, biharmonicWorst, bentWorst, tensedWorst, sphereWorst, linearWorst);
      ARTICULATE_CHECK(failures, tensedWorst < linearWorst, "sphere with tension " << tensedWorst << " against linear " << linearWorst);
      ARTICULATE_CHECK(failures, filledHarmonic == n && harmonicWorst < 2e-3 && biharmonicWorst < 2e-3,
        "cubics " << harmonicWorst << " " << biharmonicWorst << " (" << filledHarmonic << " filled)");
      ARTICULATE_CHECK(failures, bentWorst < sphereWorst, "sphere " << bentWorst << " against " << sphereWorst);

      // At half resolution (CoarseHoleSize): the same sphere and the
      // harmonic cubic from 2 x 2 blocks, interpolated back. The cubic's
      // block means are its values at the blocks' centres (its Laplacian is
      // zero), so what is left is the bilinear interpolation's error,
      // h^2 / 8 |f''| <= 0.12 mm here; only the hole's pixels change.
      {
        // The truth with the hole emptied, and the worst difference inside it.
        auto emptied = [&](std::vector<float> v) {
          for (std::size_t k = 0; k < v.size(); ++k)
          {
            v[k] = hole[k] ? 0.0f : v[k];
          }
          return v;
        };
        auto worstInHole = [&](const std::vector<float>& a, const std::vector<float>& b) {
          double worst = 0;
          for (std::size_t k = 0; k < a.size(); ++k)
          {
            worst = hole[k] ? std::max(worst, static_cast<double>(std::abs(a[k] - b[k]))) : worst;
          }
          return worst;
        };
        HoleFillOptions coarse = curvatureOnly;
        coarse.Biharmonic.CoarseHoleSize = 1;
        HoleFillOptions coarseTensed = exact;
        coarseTensed.Biharmonic.CoarseHoleSize = 1;
        auto coarseSphere = emptied(trueSphere), coarseCubic = emptied(trueHarmonic);
        const long coarseFilled = FillHoles({ &coarseSphere }, valid, hole, w, h, coarse);
        FillHoles({ &coarseCubic }, valid, hole, w, h, coarseTensed);
        long coarseOthers = 0;
        for (std::size_t k = 0; k < x.size(); ++k)
        {
          coarseOthers += !hole[k] && coarseSphere[k] != trueSphere[k];
        }
        const double coarseSphereWorst = worstInHole(coarseSphere, trueSphere);
        const double coarseCubicWorst = worstInHole(coarseCubic, trueHarmonic);
        std::printf("at half resolution: sphere within %.3f mm (%.3f from the full resolution's), harmonic cubic "
                    "within %.3f mm\n", coarseSphereWorst, worstInHole(coarseSphere, bentSphere), coarseCubicWorst);
        ARTICULATE_CHECK(failures, coarseFilled == n && coarseOthers == 0, coarseFilled << " filled, " << coarseOthers << " others changed");
        ARTICULATE_CHECK(failures, coarseCubicWorst < 0.12 && coarseCubicWorst > harmonicWorst,
          "cubic at half resolution " << coarseCubicWorst << " (full " << harmonicWorst << ")");
        ARTICULATE_CHECK(failures, coarseSphereWorst < sphereWorst && coarseSphereWorst < 0.5 * linearWorst,
          "sphere at half resolution " << coarseSphereWorst << " against the thesis's " << sphereWorst << ", linear " << linearWorst);
        // With the defaults (a membrane, the soft border as data) the cells'
        // energy is the pixels' (the rows scaled, BiharmonicFilling.cxx):
        // the same surface as at full resolution, to well within the
        // membrane's own flattening of the sphere.
        HoleFillOptions defaults, defaultsCoarse;
        defaults.Biharmonic.CoarseHoleSize = 0;
        defaultsCoarse.Biharmonic.CoarseHoleSize = 1;
        auto fine = emptied(trueSphere), halved = emptied(trueSphere);
        FillHoles({ &fine }, valid, hole, w, h, defaults);
        FillHoles({ &halved }, valid, hole, w, h, defaultsCoarse);
        const double fineWorst = worstInHole(fine, trueSphere), apart = worstInHole(fine, halved);
        std::printf("with the defaults: sphere within %.3f mm at full resolution, the half resolution's %.3f mm "
                    "from it\n", fineWorst, apart);
        ARTICULATE_CHECK(failures, apart < 0.25 * fineWorst, "defaults at half resolution " << apart << " from full, which is "
                                                                                            << fineWorst << " from the sphere");
      }

      // A robust border: three wrong pixels beside the hole (a shadow's edge,
      // 30 mm off) set the slope when fixed; as robust data they are ignored.
      auto robust = trueSphere;
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        if (hole[k])
        {
          robust[k] = 0.0f;
        }
      }
      for (int j = 22; j < 25; ++j)
      {
        robust[static_cast<std::size_t>(j) * w + 61] += 30.0f; // just right of the hole (r 8 about 52, 24)
      }
      auto fixedBorder = robust, fixedClean = trueSphere, softClean = trueSphere;
      HoleFillOptions soft = exact;
      soft.Biharmonic.SoftBorderWidth = 4;
      soft.Biharmonic.RobustIterations = 3;
      FillHoles({ &robust }, valid, hole, w, h, soft);
      FillHoles({ &fixedBorder }, valid, hole, w, h, exact);
      FillHoles({ &fixedClean }, valid, hole, w, h, exact);
      FillHoles({ &softClean }, valid, hole, w, h, soft);
      // Against the same options' filling of the clean border.
      double robustWorst = 0, fixedWorst = 0, othersChanged = 0;
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        if (hole[k])
        {
          robustWorst = std::max(robustWorst, static_cast<double>(std::abs(robust[k] - softClean[k])));
          fixedWorst = std::max(fixedWorst, static_cast<double>(std::abs(fixedBorder[k] - fixedClean[k])));
        }
        else
        {
          othersChanged += robust[k] != fixedBorder[k];
        }
      }
      std::printf("three border pixels 30 mm off move the filling: fixed border %.2f mm, robust border %.2f mm\n",
        fixedWorst, robustWorst);
      ARTICULATE_CHECK(failures, fixedWorst > 5.0 && robustWorst < 0.3 && othersChanged == 0,
        "outliers: fixed " << fixedWorst << ", robust " << robustWorst << ", " << othersChanged << " valid pixels changed");
    }

    // Along the rays: a steep plane seen by a pinhole camera (f 100 pixels),
    // its points (x, y, z) = ((u - 32) z / f, (v - 24) z / f, z). The depth
    // is affine, so both fillings give it back; x and y are not, and only
    // the filling along the rays (x / z and y / z filled, affine) puts every
    // filled point back on its pixel's ray.
    {
      const int pw = 64, ph = 48;
      const std::size_t pn = static_cast<std::size_t>(pw) * ph;
      std::vector<float> px(pn), py(pn), pz(pn);
      std::vector<std::uint8_t> pvalid(pn, 1), phole(pn, 0);
      for (int j = 0; j < ph; ++j)
        for (int i = 0; i < pw; ++i)
        {
          const std::size_t k = static_cast<std::size_t>(j) * pw + i;
          pz[k] = static_cast<float>(400.0 + 2.0 * (i - 32) + 1.0 * (j - 24));
          px[k] = static_cast<float>((i - 32) * pz[k] / 100.0);
          py[k] = static_cast<float>((j - 24) * pz[k] / 100.0);
          if ((i - 30) * (i - 30) + (j - 20) * (j - 20) <= 64)
          {
            phole[k] = 1;
            pvalid[k] = 0;
          }
        }
      const std::vector<float> tx = px, ty = py, tz = pz;
      HoleFillOptions alike;
      alike.Method = HoleFillMethod::Biharmonic;
      alike.BorderWidth = 0; // the valid pixels as they are, so that none may change
      HoleFillOptions rays = alike;
      rays.RayDepthChannel = 2;
      auto offRay = [&](const HoleFillOptions& o, double& depthWorst, double& validChanged) {
        std::vector<float> fx = tx, fy = ty, fz = tz;
        for (std::size_t k = 0; k < pn; ++k)
        {
          if (phole[k])
          {
            fx[k] = fy[k] = fz[k] = 0.0f;
          }
        }
        FillHoles({ &fx, &fy, &fz }, pvalid, phole, pw, ph, o);
        double worst = 0.0;
        depthWorst = validChanged = 0.0;
        for (std::size_t k = 0; k < pn; ++k)
        {
          const int i = static_cast<int>(k % pw), j = static_cast<int>(k / pw);
          if (phole[k])
          {
            worst = std::max({ worst, std::abs(fx[k] / fz[k] - (i - 32) / 100.0), std::abs(fy[k] / fz[k] - (j - 24) / 100.0) });
            depthWorst = std::max(depthWorst, static_cast<double>(std::abs(fz[k] - tz[k])));
          }
          else
          {
            validChanged += fx[k] != tx[k] || fy[k] != ty[k] || fz[k] != tz[k];
          }
        }
        return worst;
      };
      double alikeDepth = 0, raysDepth = 0, alikeChanged = 0, raysChanged = 0;
      const double alikeOff = offRay(alike, alikeDepth, alikeChanged), raysOff = offRay(rays, raysDepth, raysChanged);
      std::printf("a pinhole's plane: filled points off their rays by %.2g (every channel alike) and %.2g (along the "
                  "rays); depth within %.2g and %.2g mm\n",
        alikeOff, raysOff, alikeDepth, raysDepth);
      ARTICULATE_CHECK(failures, raysOff < 1e-5 && alikeOff > 10 * raysOff && raysDepth < 1e-2 &&
          std::abs(raysDepth - alikeDepth) < 1e-3 && alikeChanged == 0 && raysChanged == 0,
        "along the rays: " << raysOff << " against " << alikeOff << ", depth " << raysDepth << " / " << alikeDepth
                           << ", " << raysChanged << " valid pixels changed");
    }

    // Bad sizes.
    bool refused = false;
    try
    {
      std::vector<std::uint8_t> shortMask(10, 0);
      FillHoles({ &plane }, shortMask, hole, w, h);
    }
    catch (const std::exception& e)
    {
      refused = std::string(e.what()).find("a mask of 10 pixels for an image of 80x60") != std::string::npos;
    }
    ARTICULATE_CHECK(failures, refused, "a mask of the wrong size");
  }
  {
    // The lipstick search: a face of 120 x 100 valid pixels, its light
    // falling off from left to right (80 -> 40 grey) so that no absolute
    // threshold separates lips and skin; lips twice as bright as the skin
    // around them, a bar of 40 x 6 in the lower middle; a marker dot as
    // bright beside them. Rows are upright: the mouth is near row 0.
    const int w = 160, h = 120;
    std::vector<float> texture(static_cast<std::size_t>(w) * h, 0.0f);
    std::vector<std::uint8_t> valid(texture.size(), 0);
    for (int j = 10; j < 110; ++j)
      for (int i = 20; i < 140; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        valid[k] = 1;
        const float skin = 80.0f - 40.0f * (i - 20) / 120.0f;
        const bool lips = i >= 60 && i < 100 && j >= 20 && j < 26;
        const bool marker = i >= 52 && i < 56 && j >= 38 && j < 42; // inside the search box
        texture[k] = (lips || marker) ? 2.0f * skin : skin;
      }
    bool found = false;
    const auto region = FindLipstickRegion(texture, valid, w, h, {}, &found);
    // The lips' box 60-99 x 20-25, grown by 40 / 3 + 1 = 14 on its left and
    // right, 40 / 4 + 1 = 11 above and below.
    ARTICULATE_CHECK(failures, found && region == (std::array<int, 4>{ { 46, 113, 9, 36 } }),
      "lipstick region " << region[0] << "-" << region[1] << " x " << region[2] << "-" << region[3]);
    // The lipstick fading toward the corner away from the light (2 -> 1.3
    // times the skin over its last 15 columns): past column 90 it is 1.16-1.24
    // times its neighbourhood, under BrightRatio and over WeakBrightRatio.
    // The hysteresis finds the corner again. (That it widens the box only
    // sideways, not down onto a bright chin, TestMouthCavity's open mouths
    // check.)
    std::vector<float> dim = texture;
    for (int j = 20; j < 26; ++j)
      for (int i = 85; i < 100; ++i)
      {
        const float skin = 80.0f - 40.0f * (i - 20) / 120.0f;
        dim[static_cast<std::size_t>(j) * w + i] = (2.0f - 0.7f * (i - 85) / 14.0f) * skin;
      }
    LipstickSearchOptions strongOnly;
    strongOnly.WeakBrightRatio = 0.0;
    const auto cut = FindLipstickRegion(dim, valid, w, h, strongOnly, &found);
    const auto corner = FindLipstickRegion(dim, valid, w, h, {}, &found);
    std::printf("lipstick with a dim corner: %d-%d x %d-%d without the hysteresis, %d-%d x %d-%d with it\n", cut[0],
      cut[1], cut[2], cut[3], corner[0], corner[1], corner[2], corner[3]);
    ARTICULATE_CHECK(failures, cut[1] < 113 && found && corner[0] == 46 && corner[1] == 113 && corner[2] == 9 &&
        corner[3] == 36,
      "dim corner: " << cut[0] << "-" << cut[1] << " x " << cut[2] << "-" << cut[3] << " / " << corner[0] << "-"
                     << corner[1] << " x " << corner[2] << "-" << corner[3]);
    for (std::size_t k = 0; k < texture.size(); ++k)
    {
      texture[k] = valid[k] ? 80.0f - 40.0f * (static_cast<int>(k % w) - 20) / 120.0f : 0.0f;
    }
    const auto none = FindLipstickRegion(texture, valid, w, h, {}, &found);
    // No lipstick: the search box, the face's middle half in width, its lowest 2/5.
    ARTICULATE_CHECK(failures, !found && none == (std::array<int, 4>{ { 50, 109, 10, 50 } }),
      "without lipstick " << none[0] << "-" << none[1] << " x " << none[2] << "-" << none[3]);
    // The cavity: removed pixels and the invalid ones joined to them, not a
    // hole that reaches the region's border.
    std::vector<std::uint8_t> removed(texture.size(), 0), open = valid;
    const int roi[4] = { 40, 119, 10, 50 };
    for (int j = 20; j < 26; ++j)
      for (int i = 70; i < 90; ++i)
      {
        removed[static_cast<std::size_t>(j) * w + i] = i < 80;
        open[static_cast<std::size_t>(j) * w + i] = i < 80; // the right half invalid, joined to the removed
      }
    for (int j = 30; j < 51; ++j)
    {
      removed[static_cast<std::size_t>(j) * w + 100] = 1; // a removed line touching the region's top
      open[static_cast<std::size_t>(j) * w + 101] = 0;    // and an invalid line beside it
    }
    const auto cavity = MouthCavityRegion(removed, open, roi, w, h);
    long inside = 0, line = 0, beside = 0;
    for (int j = 20; j < 26; ++j)
      for (int i = 70; i < 90; ++i)
        inside += cavity[static_cast<std::size_t>(j) * w + i];
    for (int j = 30; j < 51; ++j)
    {
      line += cavity[static_cast<std::size_t>(j) * w + 100];
      beside += cavity[static_cast<std::size_t>(j) * w + 101];
    }
    ARTICULATE_CHECK(failures, inside == 120 && line == 21 && beside == 0,
      "cavity: " << inside << " of 120 inside, " << line << " of 21 removed, " << beside << " leaking pixels");
  }
  // The filter's defaults are the kernel's (written once, in HoleFillOptions).
  {
    const articulate::HoleFillOptions kernel;
    vtkNew<vtkHoleFillFilter> filter;
    ARTICULATE_CHECK(failures, filter->GetKernelSize() == kernel.KernelSize && filter->GetIterations() == kernel.Iterations &&
        filter->GetBorderWidth() == kernel.BorderWidth && filter->GetMethod() == vtkHoleFillFilter::BIHARMONIC &&
        kernel.Method == articulate::HoleFillMethod::Biharmonic &&
        filter->GetTension() == kernel.Biharmonic.Tension &&
        filter->GetSoftBorderWidth() == kernel.Biharmonic.SoftBorderWidth &&
        filter->GetBorderNoise() == kernel.Biharmonic.BorderNoise &&
        filter->GetRobustIterations() == kernel.Biharmonic.RobustIterations &&
        filter->GetCoarseHoleSize() == kernel.Biharmonic.CoarseHoleSize,
      "vtkHoleFillFilter's defaults " << filter->GetKernelSize() << " " << filter->GetIterations() << " "
                                      << filter->GetBorderWidth());
  }
  // The columns' filter: per-pixel noise on a plane with a 6 mm step across
  // the columns (a lid's edge) falls by more than half, and the step stays
  // where it is unless the edge stop is off.
  {
    const int w = 40, h = 40;
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.5);
    std::vector<float> z(static_cast<std::size_t>(w) * h), truth(z.size());
    std::vector<std::uint8_t> valid(z.size(), 1);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        truth[k] = static_cast<float>(300 + 0.2 * j + (j >= 20 ? 6.0 : 0.0));
        z[k] = static_cast<float>(truth[k] + noise(random));
      }
    auto kept = z, blurred = z;
    SmoothColumns({ &kept }, 0, valid, w, h, 5, 2, 3.0);
    SmoothColumns({ &blurred }, 0, valid, w, h, 5, 2, 1e6);
    double before = 0, after = 0, stepKept = 0, stepBlurred = 0;
    long count = 0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        if (j >= 3 && j < h - 3 && (j < 17 || j >= 23))
        {
          before += (z[k] - truth[k]) * (z[k] - truth[k]);
          after += (kept[k] - truth[k]) * (kept[k] - truth[k]);
          ++count;
        }
        if (j == 19 || j == 20)
        {
          stepKept = std::max(stepKept, static_cast<double>(std::abs(kept[k] - truth[k])));
          stepBlurred = std::max(stepBlurred, static_cast<double>(std::abs(blurred[k] - truth[k])));
        }
      }
    before = std::sqrt(before / count);
    after = std::sqrt(after / count);
    std::printf("columns' filter: noise %.3f -> %.3f mm; beside a 6 mm step off by %.2f mm (without the edge stop %.2f)\n",
      before, after, stepKept, stepBlurred);
    ARTICULATE_CHECK(failures, after < 0.5 * before && stepKept < 2.0 && stepBlurred > 2.0,
      "columns' filter: " << before << " -> " << after << ", step " << stepKept << " / " << stepBlurred);
    bool refused = false;
    try
    {
      SmoothColumns({ &kept }, 1, valid, w, h, 5, 1, 3.0);
    }
    catch (const std::exception& e)
    {
      refused = std::string(e.what()).find("guide channel 1") != std::string::npos;
    }
    ARTICULATE_CHECK(failures, refused, "a guide channel that is not there");
  }

  // The decoder's reliability in the mouth: a flat frame (no depth edge)
  // with a dim patch inside the region of interest and one outside it.
  {
    const int w = 40, h = 30;
    std::vector<float> z(w * h, 300.0f), texture(w * h, 100.0f), modulation(w * h, 50.0f);
    std::vector<std::uint8_t> valid(w * h, 1);
    auto patch = [&](int i0, int j0) {
      for (int j = j0; j < j0 + 4; ++j)
        for (int i = i0; i < i0 + 6; ++i)
          modulation[static_cast<std::size_t>(j) * w + i] = 10.0f;
    };
    patch(17, 13); // inside the region
    patch(1, 1);   // outside it
    MouthOptions options;
    options.Roi[0] = 10;
    options.Roi[1] = 30;
    options.Roi[2] = 8;
    options.Roi[3] = 22;
    // Removed pixels, and of them those in the dim patch of the region.
    auto removedCount = [&](const MouthEvidence& evidence) {
      const auto removed = FindMouthInterior(z, texture, valid, w, h, options, evidence);
      int count = 0, inPatch = 0;
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
        {
          const bool r = removed[static_cast<std::size_t>(j) * w + i] != 0;
          count += r;
          inPatch += r && i >= 17 && i < 23 && j >= 13 && j < 17;
        }
      return std::make_pair(count, inPatch);
    };
    auto byModulation = [&](double relative, const std::vector<float>& m) {
      options.MinimumRelativeModulation = relative;
      return removedCount(MouthEvidence{ m, {} });
    };
    const auto off = byModulation(0.0, modulation);
    const auto on = byModulation(0.4, modulation);
    const auto none = byModulation(0.4, {});
    ARTICULATE_CHECK(failures, off.first == 0, "without the reliability: " << off.first << " removed");
    ARTICULATE_CHECK(failures, on.first == 24 && on.second == 24, "with it: " << on.first << " removed, " << on.second
                                                                            << " of the 24 dim ones in the region");
    ARTICULATE_CHECK(failures, none.first == 0, "without a modulation: " << none.first << " removed");
    // The fringe residual alike: the same two patches high (0.3) where the
    // rest has the noise's 0.02; removed above the maximum, in the region only.
    std::vector<float> residual(w * h, 0.02f);
    for (std::size_t k = 0; k < residual.size(); ++k)
    {
      residual[k] = modulation[k] < 20.0f ? 0.3f : 0.02f;
    }
    options.MinimumRelativeModulation = 0.0;
    for (double most : { 0.0, 0.2, 0.5 })
    {
      options.MaximumFringeResidual = most;
      const auto removed = removedCount(MouthEvidence{ {}, residual });
      const int expected = most == 0.2 ? 24 : 0; // off at 0; 0.5 is above the patch's 0.3
      ARTICULATE_CHECK(failures, removed.first == expected && removed.second == expected,
        "maximum fringe residual " << most << ": " << removed.first << " removed, " << removed.second
                                   << " in the patch");
    }
    options.MaximumFringeResidual = 0.0;
  }

  // The rows' binomial filter against its definition, pass by pass: each
  // valid pixel the mean of its valid neighbours within the kernel, weighted
  // by the taps and renormalized; invalid pixels untouched. Random masks
  // (runs of every length, rows wholly invalid), several kernels and passes.
  for (const auto& setting : { std::array<int, 3>{ 5, 2, 30 }, std::array<int, 3>{ 3, 1, 70 },
         std::array<int, 3>{ 7, 3, 90 } })
  {
    const int size = setting[0], passes = setting[1], w = 53, h = 9;
    std::bernoulli_distribution coin(setting[2] / 100.0);
    std::uniform_real_distribution<float> value(-50.0f, 50.0f);
    std::vector<std::uint8_t> ok(static_cast<std::size_t>(w) * h);
    // Two channels at once (the runs and weights are shared; the values not).
    std::vector<std::vector<float>> ours(2, std::vector<float>(ok.size()));
    for (std::size_t k = 0; k < ok.size(); ++k)
    {
      ok[k] = k / w == 4 ? 0 : coin(random); // row 4 has no valid pixel
      for (auto& channel : ours)
      {
        channel[k] = ok[k] ? value(random) : std::nanf("");
      }
    }
    const auto taps = BinomialKernel(size);
    std::vector<std::vector<double>> references;
    for (const auto& channel : ours)
    {
      std::vector<double> reference(channel.begin(), channel.end());
      for (int pass = 0; pass < passes; ++pass)
      {
        const std::vector<double> before = reference;
        for (int j = 0; j < h; ++j)
          for (int i = 0; i < w; ++i)
          {
            const std::size_t k = static_cast<std::size_t>(j) * w + i;
            double sum = 0, weight = 0;
            for (int q = -size / 2; ok[k] && q <= size / 2; ++q)
            {
              if (i + q >= 0 && i + q < w && ok[k + q])
              {
                sum += taps[static_cast<std::size_t>(q + size / 2)] * before[k + q];
                weight += taps[static_cast<std::size_t>(q + size / 2)];
              }
            }
            reference[k] = ok[k] ? sum / weight : before[k];
          }
      }
      references.push_back(std::move(reference));
    }
    SmoothRows({ &ours[0], &ours[1] }, ok, w, h, size, passes);
    double worst = 0;
    int untouched = 0, invalid = 0;
    for (std::size_t c = 0; c < ours.size(); ++c)
    {
      for (std::size_t k = 0; k < ok.size(); ++k)
      {
        if (ok[k])
        {
          worst = std::max(worst, std::abs(ours[c][k] - references[c][k]));
        }
        else
        {
          ++invalid;
          untouched += std::isnan(ours[c][k]);
        }
      }
    }
    ARTICULATE_CHECK(failures, worst < 1e-4 && untouched == invalid,
      "rows' filter, kernel " << size << ", " << passes << " passes: " << worst << " from its definition, "
                              << invalid - untouched << " invalid pixels changed");
  }

  // Methods by name, both ways.
  ARTICULATE_CHECK(failures, vtkHoleFillFilter::GetMethodFromName("biharmonic") == vtkHoleFillFilter::BIHARMONIC &&
      vtkHoleFillFilter::GetMethodFromName("derivative-smoothing") == vtkHoleFillFilter::DERIVATIVE_SMOOTHING &&
      vtkHoleFillFilter::GetMethodFromName("telea") == -1 &&
      std::string(vtkHoleFillFilter::GetMethodName(vtkHoleFillFilter::BIHARMONIC)) == "biharmonic",
    "hole-filling method names");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
