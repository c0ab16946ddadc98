// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqFiberJointHistogramFetcher
 * @brief Computes the joint histogram of a Fiber Surface representation's two fields on the
 * server and brings the small result to the client.
 *
 * The editor panel runs in the client, but the data lives on the (data) server and may be
 * split over MPI ranks. So, as ParaView's 2D transfer function editor does in 5.11
 * (vtkSMTransferFunction2DProxy::ComputeDataHistogram2D), this builds a short server-side
 * pipeline of unregistered proxies on the representation's input:
 *
 *   "Fiber Joint Histogram" (counts over the GLOBAL finite ranges from the data information,
 *   so every rank bins alike) -> "ReductionFilter" (PostGatherHelperName vtkImageMathematics:
 *   sums the ranks' Count images on the root; a single process passes through) ->
 *   "ClientServerMoveData" (root -> client, as vtkImageData).
 *
 * vtkImageMathematics keeps only the active scalars, so the histogram runs with LogScale off
 * (Count active) and the client rebuilds LogCount and the FiberRange1/2 field data from the
 * image geometry (origin = min + bin/2, spacing = bin width). The proxies are kept and reused
 * while the input stays the same, so a refresh only re-executes them.
 *
 * The arrays are chosen and checked by the representation's rule (FiberFieldArrays.h), applied
 * to the input's data information.
 */
#ifndef pqFiberJointHistogramFetcher_h
#define pqFiberJointHistogramFetcher_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#include <string> // for std::string

class vtkImageData;
class vtkPVDataInformation;
class vtkSMProxy;
class vtkSMSourceProxy;

class pqFiberJointHistogramFetcher
{
public:
  pqFiberJointHistogramFetcher();
  ~pqFiberJointHistogramFetcher();

  /**
   * The histogram (bins x bins, arrays Count and LogCount, field data FiberRange1/2, as
   * vtkFiberJointHistogram makes it) of `representation`'s resolved FiberArray1/2 over its
   * Input, or null with `error` set. `names` receives the resolved array names.
   */
  vtkSmartPointer<vtkImageData> Fetch(
    vtkSMProxy* representation, int bins, std::string names[2], std::string& error);

  /**
   * The arrays a Fiber Surface representation draws for `requested` names (empty: default)
   * over data described by `info`. False with `error` set when there are none usable.
   */
  static bool ResolveArrays(vtkPVDataInformation* info, const std::string requested[2],
    const int associations[2], std::string resolved[2], std::string& error);

  /// Drops the server-side proxies (the next Fetch creates them again).
  void Release();

private:
  pqFiberJointHistogramFetcher(const pqFiberJointHistogramFetcher&) = delete;
  void operator=(const pqFiberJointHistogramFetcher&) = delete;

  vtkWeakPointer<vtkSMProxy> Input;
  unsigned int InputPort = 0;
  vtkSmartPointer<vtkSMSourceProxy> Histogram;
  vtkSmartPointer<vtkSMSourceProxy> Reduction;
  vtkSmartPointer<vtkSMSourceProxy> Mover;
};

#endif
