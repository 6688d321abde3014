// The one Embind file: registrations only (conversions in convert.h, the readers in js_reader.h
// and js_c3d.h).
// Bound for the JS API in web/lib/, the only public surface. No exception crosses into JS: the
// reader reports failures as values; running out of memory can still throw, and JS then drops the
// module instance.

#include <emscripten/bind.h>
#include <emscripten/heap.h>

#include "js_analysis.h"
#include "js_c3d.h"
#include "js_emg.h"
#include "js_events.h"
#include "js_plates.h"
#include "js_segments.h"
#include "js_reader.h"

namespace {

// The size of the wasm memory in bytes, for diagnostics (the benchmark reports it).
double heap_bytes() { return static_cast<double>(emscripten_get_heap_size()); }

}  // namespace

EMSCRIPTEN_BINDINGS(sixdof) {
  using sixdof::wasm::JsReader;
  emscripten::class_<JsReader>("_Reader")
      .constructor<size_t, double>()
      .function("_buffer", &JsReader::buffer)
      .function("_bufferSize", &JsReader::buffer_size)
      .function("_feed", &JsReader::feed)
      .function("_finish", &JsReader::finish)
      .function("_bytesRead", &JsReader::bytes_read)
      .function("_rowsRead", &JsReader::rows_read)
      .function("_error", &JsReader::error)
      .function("_estimatedRows", &JsReader::estimated_rows)
      .function("_drain", &JsReader::drain)
      .function("_blockArrays", &JsReader::block_arrays)
      .function("_blockPaths", &JsReader::block_paths)
      .function("_take", &JsReader::take);
  using sixdof::wasm::JsC3d;
  emscripten::class_<JsC3d>("_C3d")
      .constructor<double>()
      .function("_buffer", &JsC3d::buffer)
      .function("_parse", &JsC3d::parse)
      .function("_error", &JsC3d::error)
      .function("_suffixes", &JsC3d::suffixes)
      .function("_take", &JsC3d::take)
      .function("_blockArrays", &JsC3d::block_arrays)
      .function("_blockPaths", &JsC3d::block_paths);
  emscripten::function("_startsLikeC3d", &sixdof::wasm::starts_like_c3d);
  using sixdof::wasm::JsAnalysis;
  emscripten::class_<JsAnalysis>("_Analysis")
      .constructor<emscripten::val, emscripten::val, emscripten::val, double, double, std::string>()
      .function("_setPlates", &JsAnalysis::set_plates)
      .function("_setChannels", &JsAnalysis::set_channels)
      .function("_parse", &JsAnalysis::parse)
      .function("_prepare", &JsAnalysis::prepare)
      .function("_run", &JsAnalysis::run)
      .function("_release", &JsAnalysis::release);
  using sixdof::wasm::JsStatistics;
  emscripten::class_<JsStatistics>("_Statistics")
      .constructor<double, double, bool>()
      .function("_views", &JsStatistics::views)
      .function("_run", &JsStatistics::run);
  using sixdof::wasm::JsPlateEvents;
  emscripten::class_<JsPlateEvents>("_PlateEvents")
      .constructor<emscripten::val, double, emscripten::val, double>()
      .function("_views", &JsPlateEvents::views)
      .function("_run", &JsPlateEvents::run);
  using sixdof::wasm::JsPlateContacts;
  emscripten::class_<JsPlateContacts>("_PlateContacts")
      .constructor<emscripten::val, emscripten::val>()
      .function("_views", &JsPlateContacts::views)
      .function("_run", &JsPlateContacts::run);
  using sixdof::wasm::JsMarkerEvents;
  emscripten::class_<JsMarkerEvents>("_MarkerEvents")
      .constructor<emscripten::val, emscripten::val, double>()
      .function("_views", &JsMarkerEvents::views)
      .function("_run", &JsMarkerEvents::run);
  using sixdof::wasm::JsCrossings;
  emscripten::class_<JsCrossings>("_Crossings")
      .constructor<double>()
      .function("_views", &JsCrossings::views)
      .function("_run", &JsCrossings::run);
  using sixdof::wasm::JsCycles;
  emscripten::class_<JsCycles>("_Cycles")
      .constructor<double, double, double>()
      .function("_views", &JsCycles::views)
      .function("_run", &JsCycles::run);
  using sixdof::wasm::JsMarkerSegments;
  emscripten::class_<JsMarkerSegments>("_MarkerSegments")
      .constructor<emscripten::val, emscripten::val, double>()
      .function("_views", &JsMarkerSegments::views)
      .function("_run", &JsMarkerSegments::run)
      .function("_derive", &JsMarkerSegments::derive);
  using sixdof::wasm::JsLowerBody;
  emscripten::class_<JsLowerBody>("_LowerBody")
      .constructor<emscripten::val, double>()
      .function("_views", &JsLowerBody::views)
      .function("_run", &JsLowerBody::run);
  using sixdof::wasm::JsEmg;
  emscripten::class_<JsEmg>("_Emg")
      .constructor<double>()
      .function("_views", &JsEmg::views)
      .function("_onsets", &JsEmg::onsets)
      .function("_spectrum", &JsEmg::spectrum);
  emscripten::function("_findCycles", &sixdof::wasm::find_cycles);
  emscripten::function("_eventMeaning", &sixdof::wasm::event_meaning);
  emscripten::function("_heapBytes", &heap_bytes);
  emscripten::function("_specKinds", &sixdof::wasm::spec_kinds);
  emscripten::function("_formatSpec", &sixdof::wasm::format_spec);
}
