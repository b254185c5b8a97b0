#include "study/force_link.h"

#include <dlfcn.h>
#include <zmq.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

#include "fmt/format.h"
#include "nlohmann/json.hpp"

namespace vsl::study {

namespace {

const char* kComponents[6] = {"F_X", "F_Y", "F_Z", "M_X", "M_Y", "M_Z"};
const char* kRecordHeader = "instance,seq,time_s,F_X_N,F_Y_N,F_Z_N,M_X_N_m,M_Y_N_m,M_Z_N_m,round_trip_ms,sent";

using Clock = std::chrono::steady_clock;

// The first characters of a message, printable, for an error.
std::string Excerpt(const std::string& m) {
  std::string out;
  for (char c : m.substr(0, 80)) out += (c >= 32 && c < 127) ? c : '?';
  return m.size() > 80 ? out + "..." : out;
}

// 17 significant digits: strtod reads them back to the same double.
std::string Exact(double x) { return fmt::format("{:.17g}", x); }

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// libzmq, loaded when the first live link opens rather than linked: linked, it and the 13
// libraries it needs (Kerberos, libsodium, OpenPGM, NORM, ...) were mapped and relocated at every
// start of `vsl`, about 10 % of the page faults of a warm Mariner run, for a link few runs use.
// The functions this file calls, each by the declaration <zmq.h> gives it.
#define VSL_ZMQ_FUNCTIONS(X) \
  X(zmq_close) \
  X(zmq_connect) \
  X(zmq_ctx_new) \
  X(zmq_ctx_term) \
  X(zmq_errno) \
  X(zmq_msg_close) \
  X(zmq_msg_data) \
  X(zmq_msg_init) \
  X(zmq_msg_more) \
  X(zmq_msg_recv) \
  X(zmq_msg_size) \
  X(zmq_poll) \
  X(zmq_send) \
  X(zmq_setsockopt) \
  X(zmq_socket) \
  X(zmq_socket_monitor) \
  X(zmq_strerror)

struct ZeroMq {
#define VSL_ZMQ_MEMBER(f) decltype(&::f) f = nullptr;
  VSL_ZMQ_FUNCTIONS(VSL_ZMQ_MEMBER)
#undef VSL_ZMQ_MEMBER
};

ZeroMq zero_mq;
std::string zero_mq_error;  // why it could not be loaded, empty once it is

// Loads libzmq once per process; false, with why, when it is not installed or lacks a function.
bool LoadZeroMq(std::string* error) {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* soname = VSL_ZMQ_SONAME;
    void* handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      zero_mq_error = std::string("a link module needs ZeroMQ (") + soname +
                      ", Debian package libzmq5), which cannot be loaded: " + (e ? e : "dlopen failed");
      return;
    }
#define VSL_ZMQ_LOAD(f)                                                                                   \
  zero_mq.f = reinterpret_cast<decltype(&::f)>(dlsym(handle, #f));                                        \
  if (!zero_mq.f) {                                                                                       \
    zero_mq_error = std::string("a link module needs ZeroMQ 4.3 or later: ") + soname + " has no " + #f; \
    return;                                                                                               \
  }
    VSL_ZMQ_FUNCTIONS(VSL_ZMQ_LOAD)
#undef VSL_ZMQ_LOAD
  });
  if (!zero_mq_error.empty()) *error = zero_mq_error;
  return zero_mq_error.empty();
}

// The loaded functions; only called by a link that LoadZeroMq opened.
const ZeroMq& Zmq() { return zero_mq; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// The record.

std::unique_ptr<LinkRecorder> LinkRecorder::Open(const std::string& path, std::string* error) {
  auto r = std::unique_ptr<LinkRecorder>(new LinkRecorder());
  r->file_ = std::fopen(path.c_str(), "w");
  if (!r->file_) {
    *error = "cannot write the link record " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  std::fprintf(r->file_, "%s\n", kRecordHeader);
  std::fflush(r->file_);
  return r;
}

LinkRecorder::~LinkRecorder() {
  if (file_) std::fclose(file_);
}

void LinkRecorder::Write(const LinkRecordRow& row) {
  std::string line = fmt::format("{},{},{}", row.instance, row.seq, Exact(row.time_s));
  for (double f : row.forces) line += "," + Exact(f);
  line += fmt::format(",{:.6g},", row.round_trip_ms);
  for (size_t j = 0; j < row.sent.size(); ++j)
    line += (j ? ";" : "") + row.sent[j].first + "=" + Exact(row.sent[j].second);
  std::lock_guard<std::mutex> lock(mutex_);
  // Flushed at every row: a run that fails keeps its record up to the failure.
  std::fprintf(file_, "%s\n", line.c_str());
  std::fflush(file_);
}

std::unique_ptr<LinkReplay> LinkReplay::Read(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read the link record " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  auto r = std::unique_ptr<LinkReplay>(new LinkReplay());
  r->path_ = path;
  std::string line;
  if (!std::getline(in, line) || line != kRecordHeader) {
    *error = path + ":1: not a link record (its first line is not " + std::string(kRecordHeader) + ")";
    return nullptr;
  }
  int n = 1;
  auto number = [&](const std::string& text, double* x) {
    char* end = nullptr;
    errno = 0;
    *x = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() && errno != ERANGE;
  };
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    auto bad = [&](const std::string& why) {
      *error = fmt::format("{}:{}: {} (a row is {})", path, n, why, kRecordHeader);
      return nullptr;
    };
    if (cells.size() != 11) return bad(fmt::format("{} cells where a row has 11", cells.size()));
    LinkRecordRow row;
    row.instance = cells[0];
    row.line = n;
    double seq;
    if (!number(cells[1], &seq) || seq != std::floor(seq)) return bad("the sequence number is not an integer");
    row.seq = static_cast<long long>(seq);
    if (!number(cells[2], &row.time_s)) return bad("time_s is not a number");
    for (int k = 0; k < 6; ++k)
      if (!number(cells[3 + k], &row.forces[k])) return bad(std::string(kComponents[k]) + " is not a number");
    if (!number(cells[9], &row.round_trip_ms)) return bad("round_trip_ms is not a number");
    std::stringstream sent(cells[10]);
    std::string pair;
    while (std::getline(sent, pair, ';')) {
      const size_t eq = pair.find('=');
      double x;
      if (eq == std::string::npos || !number(pair.substr(eq + 1), &x))
        return bad("a value sent is not name=number: " + Excerpt(pair));
      row.sent.emplace_back(pair.substr(0, eq), x);
    }
    r->rows_[row.instance].push_back(std::move(row));
  }
  return r;
}

const LinkRecordRow* LinkReplay::Next(const std::string& instance) {
  auto it = rows_.find(instance);
  if (it == rows_.end() || it->second.empty()) return nullptr;
  current_[instance] = std::move(it->second.front());
  it->second.pop_front();
  return &current_[instance];
}

// ---------------------------------------------------------------------------------------------
// The link.

std::unique_ptr<ForceLink> ForceLink::Open(const LinkConfig& config, LinkRecorder* recorder, LinkReplay* replay,
                                           std::string* error) {
  auto link = std::unique_ptr<ForceLink>(new ForceLink());
  link->config_ = config;
  link->recorder_ = recorder;
  link->replay_ = replay;
  VslForceModule& d = link->descriptor_;
  d.abi_version = VSL_FORCE_MODULE_ABI_VERSION;
  d.param_count = config.n_par;
  d.input_count = config.n_in;
  d.flags = 0;  // no partials (differences, or zero in a held sample); one call at a time
  d.create = nullptr;
  d.destroy = nullptr;  // the link belongs to NativeModules
  d.evaluate = [](void* c, const VslEvaluation* e, const double* in, const double* par, double* f, double*, double*,
                  char* err, size_t n) { return static_cast<ForceLink*>(c)->Evaluate(e, in, par, f, err, n); };
  d.report = [](void* c, VslReportLine line, void* sink) { static_cast<ForceLink*>(c)->Report(line, sink); };
  if (replay) return link;

  if (!LoadZeroMq(error)) return nullptr;
  link->zmq_context_ = Zmq().zmq_ctx_new();
  if (!link->zmq_context_) {
    *error = std::string("cannot start ZeroMQ: ") + Zmq().zmq_strerror(Zmq().zmq_errno());
    return nullptr;
  }
  link->socket_ = Zmq().zmq_socket(link->zmq_context_, ZMQ_REQ);
  const int zero = 0;
  Zmq().zmq_setsockopt(link->socket_, ZMQ_LINGER, &zero, sizeof zero);
  // The monitor tells a lost peer (disconnected) from one that is slow (no event).
  const std::string monitor = fmt::format("inproc://vsl-link-monitor-{}", static_cast<void*>(link.get()));
  if (Zmq().zmq_socket_monitor(link->socket_, monitor.c_str(), ZMQ_EVENT_CONNECTED | ZMQ_EVENT_DISCONNECTED) != 0) {
    *error = std::string("cannot monitor the ZeroMQ socket: ") + Zmq().zmq_strerror(Zmq().zmq_errno());
    return nullptr;
  }
  link->monitor_ = Zmq().zmq_socket(link->zmq_context_, ZMQ_PAIR);
  Zmq().zmq_setsockopt(link->monitor_, ZMQ_LINGER, &zero, sizeof zero);
  if (Zmq().zmq_connect(link->monitor_, monitor.c_str()) != 0) {
    *error = std::string("cannot monitor the ZeroMQ socket: ") + Zmq().zmq_strerror(Zmq().zmq_errno());
    return nullptr;
  }
  if (Zmq().zmq_connect(link->socket_, config.address.c_str()) != 0) {
    *error = "ZeroMQ cannot connect to " + config.address + ": " + Zmq().zmq_strerror(Zmq().zmq_errno());
    return nullptr;
  }
  // Wait for the connection, so that a peer that is not there is said so before the run.
  const auto deadline = Clock::now() + std::chrono::duration<double>(config.timeout_s);
  for (;;) {
    const double left_ms = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
    if (left_ms <= 0) {
      *error = fmt::format("nothing answers at {} (no connection within the timeout of {:g} s, declared at {}): "
                           "start the peer first",
                           config.address, config.timeout_s, config.timeout_at);
      return nullptr;
    }
    zmq_pollitem_t item{link->monitor_, 0, ZMQ_POLLIN, 0};
    if (Zmq().zmq_poll(&item, 1, static_cast<long>(std::ceil(left_ms))) < 0 && Zmq().zmq_errno() != EINTR) {
      *error = std::string("ZeroMQ poll failed: ") + Zmq().zmq_strerror(Zmq().zmq_errno());
      return nullptr;
    }
    if (!(item.revents & ZMQ_POLLIN)) continue;
    zmq_msg_t m;
    Zmq().zmq_msg_init(&m);
    uint16_t event = 0;
    if (Zmq().zmq_msg_recv(&m, link->monitor_, 0) >= 2) std::memcpy(&event, Zmq().zmq_msg_data(&m), sizeof event);
    while (Zmq().zmq_msg_more(&m)) Zmq().zmq_msg_recv(&m, link->monitor_, 0);
    Zmq().zmq_msg_close(&m);
    if (event == ZMQ_EVENT_CONNECTED) break;
  }
  return link;
}

ForceLink::~ForceLink() {
  if (socket_) {
    Zmq().zmq_socket_monitor(socket_, nullptr, 0);
    Zmq().zmq_close(socket_);
  }
  if (monitor_) Zmq().zmq_close(monitor_);
  if (zmq_context_) Zmq().zmq_ctx_term(zmq_context_);
}

int ForceLink::Evaluate(const VslEvaluation* e, const double* inputs, const double* params, double* forces,
                        char* error, size_t error_size) {
  auto fail = [&](const std::string& why) {
    std::snprintf(error, error_size, "%s", why.c_str());
    return 1;
  };
  if (broken_) return fail("the link failed earlier in this run");
  const double t = e->time_s;
  const bool in_time = e->size >= offsetof(VslEvaluation, in_time) + sizeof(int) && e->in_time != 0;
  std::vector<double> a(inputs, inputs + config_.n_in);
  a.insert(a.end(), params, params + config_.n_par);
  // A rate: one sample per period of simulated time, held through the period (in a run in time;
  // a solve's evaluations each stand alone). The guard of 1e-9 periods puts an evaluation at
  // k / rate, computed with rounding, into period k.
  long long period = 0;
  if (config_.rate_hz > 0 && in_time) {
    period = static_cast<long long>(std::floor(t * config_.rate_hz + 1e-9));
    if (held_ && period == held_period_) {
      std::copy(held_forces_, held_forces_ + 6, forces);
      ++held_evaluations_;
      return 0;
    }
  }
  std::string why;
  const bool ok = replay_ ? Replayed(t, a.data(), forces, &why) : RoundTrip(t, in_time, a.data(), forces, &why);
  if (!ok) {
    broken_ = true;
    return fail(why);
  }
  if (config_.rate_hz > 0 && in_time) {
    held_ = true;
    held_period_ = period;
    std::copy(forces, forces + 6, held_forces_);
  }
  return 0;
}

bool ForceLink::RoundTrip(double t, bool in_time, const double* a, double* forces, std::string* why) {
  const long long seq = ++seq_;
  const int n = config_.n_in + config_.n_par;
  for (int j = 0; j < n; ++j)
    if (!std::isfinite(a[j])) {
      *why = fmt::format("{} = {} cannot be sent to the peer", config_.names[j], a[j]);
      return false;
    }
  nlohmann::json req;
  req["schema"] = "vsl.link.request";
  req["version"] = kLinkSchemaVersion;
  req["seq"] = seq;
  req["time_s"] = t;
  req["in_time"] = in_time;
  req["module"] = config_.module;
  req["instance"] = config_.instance;
  req["frame"] = config_.frame;
  for (int pass = 0; pass < 2; ++pass) {
    nlohmann::json list = nlohmann::json::array();
    for (int j = pass ? config_.n_in : 0; j < (pass ? n : config_.n_in); ++j)
      list.push_back({{"name", config_.names[j]}, {"unit", config_.units[j]}, {"value", a[j]}});
    req[pass ? "params" : "inputs"] = std::move(list);
  }
  const std::string text = req.dump();
  const auto start = Clock::now();
  // Never blocks: a REQ socket whose peer is gone would wait for it forever.
  if (Zmq().zmq_send(socket_, text.data(), text.size(), ZMQ_DONTWAIT) < 0) {
    *why = Zmq().zmq_errno() == EAGAIN
               ? fmt::format("the peer at {} is gone (lost peer): request {} cannot be sent", config_.address, seq)
               : fmt::format("cannot send request {} to {}: {}", seq, config_.address, Zmq().zmq_strerror(Zmq().zmq_errno()));
    return false;
  }
  std::string reply;
  if (!Receive(&reply, why)) {
    *why = fmt::format("{} (request {}, t = {:g} s)", *why, seq, t);
    return false;
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  ++round_trips_;
  sum_ms_ += ms;
  worst_ms_ = std::max(worst_ms_, ms);

  auto malformed = [&](const std::string& what) {
    *why = fmt::format("malformed reply to request {} from the peer at {}: {}; the reply began: {}", seq,
                       config_.address, what, Excerpt(reply));
    return false;
  };
  nlohmann::json r = nlohmann::json::parse(reply, nullptr, false);
  if (r.is_discarded() || !r.is_object()) return malformed("it is not a JSON object (docs/live-link.md)");
  if (!r.contains("version") || !r["version"].is_number_integer())
    return malformed("it has no integer \"version\"");
  if (r["version"].get<long long>() != kLinkSchemaVersion)
    return malformed(fmt::format("it is version {} of the schema, and this VSL speaks version {}",
                                 r["version"].dump(), kLinkSchemaVersion));
  if (!r.contains("seq") || !r["seq"].is_number_integer() || r["seq"].get<long long>() != seq)
    return malformed(fmt::format("its \"seq\" is {} where {} was asked", r.contains("seq") ? r["seq"].dump() : "missing",
                                 seq));
  if (r.contains("error")) {
    *why = fmt::format("the peer at {} reports an error for request {}: {}", config_.address, seq,
                       r["error"].is_string() ? r["error"].get<std::string>() : r["error"].dump());
    return false;
  }
  if (!r.contains("frame") || !r["frame"].is_string() || r["frame"].get<std::string>() != config_.frame)
    return malformed(fmt::format("its \"frame\" is {} where the declaration says \"{}\"",
                                 r.contains("frame") ? r["frame"].dump() : "missing", config_.frame));
  if (!r.contains("forces") || !r["forces"].is_object()) return malformed("it has no \"forces\" object");
  const nlohmann::json& f = r["forces"];
  for (int k = 0; k < 6; ++k) {
    if (!f.contains(kComponents[k]) || !f[kComponents[k]].is_number())
      return malformed(fmt::format("forces.{} is {}", kComponents[k],
                                   f.contains(kComponents[k]) ? "not a number" : "missing"));
    forces[k] = f[kComponents[k]].get<double>();
  }
  if (recorder_) {
    LinkRecordRow row;
    row.instance = config_.instance;
    row.seq = seq;
    row.time_s = t;
    std::copy(forces, forces + 6, row.forces);
    row.round_trip_ms = ms;
    for (int j = 0; j < n; ++j) row.sent.emplace_back(config_.names[j], a[j]);
    recorder_->Write(row);
  }
  return true;
}

bool ForceLink::Receive(std::string* reply, std::string* why) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(config_.timeout_s);
  for (;;) {
    const double left_ms = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
    if (left_ms <= 0) {
      *why = fmt::format("no reply within the timeout of {:g} s (declared at {}): the peer at {} answers late or not at all",
                         config_.timeout_s, config_.timeout_at, config_.address);
      return false;
    }
    zmq_pollitem_t items[2] = {{socket_, 0, ZMQ_POLLIN, 0}, {monitor_, 0, ZMQ_POLLIN, 0}};
    if (Zmq().zmq_poll(items, 2, static_cast<long>(std::ceil(left_ms))) < 0) {
      if (Zmq().zmq_errno() == EINTR) continue;
      *why = std::string("ZeroMQ poll failed: ") + Zmq().zmq_strerror(Zmq().zmq_errno());
      return false;
    }
    if (items[0].revents & ZMQ_POLLIN) {
      zmq_msg_t m;
      Zmq().zmq_msg_init(&m);
      if (Zmq().zmq_msg_recv(&m, socket_, 0) < 0) {
        Zmq().zmq_msg_close(&m);
        *why = std::string("cannot receive the reply: ") + Zmq().zmq_strerror(Zmq().zmq_errno());
        return false;
      }
      reply->assign(static_cast<const char*>(Zmq().zmq_msg_data(&m)), Zmq().zmq_msg_size(&m));
      const bool more = Zmq().zmq_msg_more(&m);
      Zmq().zmq_msg_close(&m);
      if (more) {
        *why = fmt::format("malformed reply from the peer at {}: several frames, where the schema has one",
                           config_.address);
        return false;
      }
      return true;
    }
    if (items[1].revents & ZMQ_POLLIN) {
      zmq_msg_t m;
      Zmq().zmq_msg_init(&m);
      uint16_t event = 0;
      if (Zmq().zmq_msg_recv(&m, monitor_, 0) >= 2) std::memcpy(&event, Zmq().zmq_msg_data(&m), sizeof event);
      while (Zmq().zmq_msg_more(&m)) Zmq().zmq_msg_recv(&m, monitor_, 0);
      Zmq().zmq_msg_close(&m);
      if (event == ZMQ_EVENT_DISCONNECTED) {
        *why = fmt::format("the peer at {} closed the connection before it replied (lost peer)", config_.address);
        return false;
      }
    }
  }
}

bool ForceLink::Replayed(double t, const double* a, double* forces, std::string* why) {
  const long long seq = ++seq_;
  const LinkRecordRow* row = replay_->Next(config_.instance);
  if (!row) {
    *why = fmt::format("the record {} has no round trip {} of instance '{}': this run goes beyond the recorded one",
                       replay_->path(), seq, config_.instance);
    return false;
  }
  const int n = config_.n_in + config_.n_par;
  auto departs = [&](const std::string& what) {
    *why = fmt::format("the run departs from the record at {}:{} (round trip {}): {}; a replay reproduces the "
                       "recorded run (the same file, study and options) only",
                       replay_->path(), row->line, seq, what);
    return false;
  };
  if (row->seq != seq) return departs(fmt::format("the record has round trip {} there", row->seq));
  if (!SameBits(row->time_s, t)) return departs(fmt::format("t = {} s where the record has {} s", Exact(t), Exact(row->time_s)));
  if (static_cast<int>(row->sent.size()) != n)
    return departs(fmt::format("{} values sent where the record has {}", n, row->sent.size()));
  for (int j = 0; j < n; ++j)
    if (row->sent[j].first != config_.names[j] || !SameBits(row->sent[j].second, a[j]))
      return departs(fmt::format("{} = {} where the record has {} = {}", config_.names[j], Exact(a[j]),
                                 row->sent[j].first, Exact(row->sent[j].second)));
  std::copy(row->forces, row->forces + 6, forces);
  ++round_trips_;
  return true;
}

void ForceLink::Report(VslReportLine line, void* sink) const {
  if (replay_) {
    line(sink, "replayed_round_trips", std::to_string(round_trips_).c_str());
    line(sink, "record", replay_->path().c_str());
  } else {
    line(sink, "address", config_.address.c_str());
    line(sink, "round_trips", std::to_string(round_trips_).c_str());
    line(sink, "round_trip_mean_ms", fmt::format("{:.4g}", round_trips_ ? sum_ms_ / round_trips_ : 0.0).c_str());
    line(sink, "round_trip_worst_ms", fmt::format("{:.4g}", worst_ms_).c_str());
  }
  if (config_.rate_hz > 0) {
    line(sink, "rate_hz", fmt::format("{:g}", config_.rate_hz).c_str());
    line(sink, "held_evaluations", std::to_string(held_evaluations_).c_str());
  }
}

}  // namespace vsl::study
