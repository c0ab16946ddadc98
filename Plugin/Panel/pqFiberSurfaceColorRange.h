// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqFiberSurfaceColorRange
 * @brief Color By over what is drawn: keeps a Fiber Surface display's colour map on the range
 * of its Color By array over the fiber surfaces, and says so.
 *
 * ParaView sets a colour map's range from the display's input, here the whole volume (0 to
 * 78.7 for Isabel's wind speed, of which the drawn surfaces use 33 to 57). A Surface display
 * shows what its input holds, so there the two agree; a fiber surface shows only the points
 * where the fields meet the polygons. This object reads that range, gathered over the ranks
 * (the representation's rendered data: its surfaces' vertices with the colour array,
 * vtkFiberSurfaceRepresentation::GetRenderedDataObject, the same as the pvpython helper
 * fibersurfaces.surface_color_range), and sets the map to it:
 * - when the display starts colouring by an array or changes it, when the input's data
 *   change, and after each polygon edit (after the drag, not during it);
 * - only while the map rescales automatically (its AutomaticRescaleRangeMode is not "Never":
 *   a custom range, set in the Color Map Editor, stays). ParaView's Rescale to Data Range
 *   still gives the whole volume's range, until the next edit.
 * description() says which range the map has, for the panel's line under the chart.
 */
#ifndef pqFiberSurfaceColorRange_h
#define pqFiberSurfaceColorRange_h

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include "vtkNew.h"         // for vtkNew
#include "vtkWeakPointer.h" // for vtkWeakPointer

class pqDataRepresentation;
class vtkEventQtSlotConnect;
class vtkSMProxy;

class pqFiberSurfaceColorRange : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqFiberSurfaceColorRange(QObject* parent = nullptr);
  ~pqFiberSurfaceColorRange() override;

  /// The Fiber Surface display to follow (null: none).
  void setRepresentation(vtkSMProxy* representation);

  /// While true (a polygon drag), changes wait; the update runs when it ends.
  void setSuspended(bool suspended);

  /// One sentence on the colour map's range (empty when the display is not coloured by an
  /// array).
  QString description() const { return this->Description; }

public Q_SLOTS:
  /// Reads the surfaces' range now and rescales the map if it rescales automatically.
  void update();
  /// update() at the next event-loop turn (after ParaView's own rescale, which follows the
  /// same property change).
  void scheduleUpdate();

Q_SIGNALS:
  void descriptionChanged(const QString& description);

private:
  Q_DISABLE_COPY(pqFiberSurfaceColorRange)
  void setDescription(const QString& description);

  vtkWeakPointer<vtkSMProxy> Representation;
  QPointer<pqDataRepresentation> Display;
  vtkNew<vtkEventQtSlotConnect> Connections;
  QTimer Timer;
  bool Suspended = false;
  bool Pending = false;
  QString Description;
};

#endif
