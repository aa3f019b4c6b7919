// SPDX-License-Identifier: GPL-3.0-or-later
#include "live_session.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "headway/live/phyphox_protocol.hpp"
#include "phone_http.hpp"

namespace headway::phone {
namespace {

using Clock = std::chrono::steady_clock;
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted = true; }

// The hooks' say, or stderr.
void say(const LiveSessionHooks& h, const std::string& line) {
  if (h.say) h.say(line);
  else std::cerr << line << '\n';
}
bool stopped(const LiveSessionHooks& h) { return h.stop ? h.stop->load() : g_interrupted.load(); }

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

QString base_url(const std::string& address) {
  const QString a = QString::fromStdString(address);
  return a.startsWith("http://") || a.startsWith("https://") ? a : "http://" + a;
}

std::size_t total_gaps(const LinkFigures& f) {
  std::size_t n = 0;
  for (const auto& s : f.sensors) n += s.gaps;
  return n;
}
double total_gap_s(const LinkFigures& f) {
  double s = 0.0;
  for (const auto& x : f.sensors) s = std::max(s, x.gap_s);
  return s;
}

// /config until it answers (a phone may take a moment), then the buffers it lacks are an error.
void check_experiment(const LiveSessionOptions& o, const LiveSessionHooks& h) {
  const auto t0 = Clock::now();
  for (;;) {
    const HttpResult r = http_get(base_url(o.address) + "/config", o.timeout_ms);
    if (r.ok) {
      const auto missing = phyphox_missing_buffers(r.body.toStdString(), headway_phyphox_buffers());
      if (missing.empty()) return;
      std::string list;
      for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
      throw std::runtime_error(o.address + ": the phone's experiment has no buffer " + list +
                               " (load resources/phyphox/headway.phyphox in phyphox)");
    }
    if (seconds_since(t0) > o.idle_s || stopped(h)) {
      throw std::runtime_error(o.address + ": no answer from phyphox (" + r.error.toStdString() +
                               "); is remote access on, and the phone on this network?");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(o.poll_ms));
  }
}

struct LinkState {
  bool up = true;
  double down_since_s = 0.0;
  std::size_t gaps_before = 0;
  double gap_s_before = 0.0;
  nlohmann::json losses = nlohmann::json::array();
};

void link_lost(LinkState& link, const LiveRecording& rec, double now_s, const QString& why, const LiveSessionHooks& h) {
  if (!link.up) return;
  link.up = false;
  link.down_since_s = now_s;
  link.gaps_before = total_gaps(rec.figures());
  link.gap_s_before = total_gap_s(rec.figures());
  say(h, "live: link lost at " + fixed(now_s, 1) + " s (" + why.toStdString() + "); retrying");
}

void link_back(LinkState& link, const LiveRecording& rec, double now_s, const LiveSessionHooks& h) {
  if (link.up) return;
  link.up = true;
  const std::size_t gaps = total_gaps(rec.figures()) - link.gaps_before;
  const double missed_s = total_gap_s(rec.figures()) - link.gap_s_before;
  say(h, "live: link back after " + fixed(now_s - link.down_since_s, 1) + " s; " +
             (gaps == 0 ? std::string("nothing missed (the phone kept the samples)")
                        : "missed " + fixed(missed_s, 2) + " s of samples (" + std::to_string(gaps) + " gaps)"));
  link.losses.push_back({{"at_s", link.down_since_s}, {"down_s", now_s - link.down_since_s}, {"gaps", gaps}, {"missed_s", missed_s}});
}

}  // namespace

std::string link_figures_line(const LinkFigures& f) {
  std::string line = "live:";
  double t_s = 0.0;
  for (LiveSensor s : kLiveSensors) {
    const auto& x = f[s];
    if (x.written > 0) t_s = std::max(t_s, x.last_t_s);
    line += std::string(" ") + to_string(s) + ' ' + (x.written > 0 ? fixed(x.rate_hz, 0) + " Hz" : "-") + ',';
  }
  std::size_t duplicates = 0;
  for (const auto& x : f.sensors) duplicates += x.duplicates;
  return "live: t " + fixed(t_s, 1) + " s |" + line.substr(5, line.size() - 6) + " | delay " + fixed(f.delay_s, 2) +
         " s | gaps " + std::to_string(total_gaps(f)) + " (" + fixed(total_gap_s(f), 2) + " s) | duplicates " +
         std::to_string(duplicates);
}

nlohmann::json run_live_session(const LiveSessionOptions& o, LiveRecording& rec, const LiveSessionHooks& h) {
  g_interrupted = false;
  if (!h.stop) std::signal(SIGINT, on_sigint);
  check_experiment(o, h);
  if (o.start && !http_get(base_url(o.address) + "/control?cmd=start", o.timeout_ms).ok) {
    throw std::runtime_error(o.address + ": /control?cmd=start was not accepted");
  }
  const auto t0 = Clock::now();
  LinkState link;
  std::string session, ended;
  std::size_t requests = 0, failures = 0, bad_replies = 0;
  double last_sample_s = 0.0, last_print_s = 0.0;
  bool any = false;
  while (ended.empty()) {
    const auto poll_start = Clock::now();
    const double now_s = seconds_since(t0);
    ++requests;
    const HttpResult r = http_get(base_url(o.address) + QString::fromStdString(
                                      phyphox_get_query(headway_phyphox_buffers(), rec.last_written_t_s())), o.timeout_ms);
    std::size_t written = 0;
    bool measuring = true;
    if (!r.ok) {
      ++failures;
      link_lost(link, rec, now_s, r.error, h);
    } else {
      try {
        const PhyphoxReply reply = parse_phyphox_get_reply(r.body.toStdString(), headway_phyphox_buffers());
        SampleChunk accepted;
        for (const auto& c : reply.chunks) {
          written += rec.add(c, seconds_since(t0), &accepted);
          if (h.samples && !accepted.samples.empty()) h.samples(accepted);
        }
        measuring = reply.status.measuring;
        if (!session.empty() && reply.status.session != session) ended = "the phone's measurement was restarted (its session changed)";
        session = reply.status.session;
        link_back(link, rec, now_s, h);
      } catch (const PhyphoxReplyError& e) {
        ++bad_replies;
        say(h, std::string("live: a reply was not phyphox's: ") + e.what());
      }
    }
    if (written > 0) {
      any = true;
      last_sample_s = seconds_since(t0);
    }
    if (ended.empty() && any && !measuring && written == 0) ended = "the phone stopped measuring";
    if (ended.empty() && seconds_since(t0) - last_sample_s > o.idle_s) {
      ended = any ? "no new samples for " + fixed(o.idle_s, 1) + " s" : "";
      if (!any) throw std::runtime_error(o.address + ": no samples in " + fixed(o.idle_s, 1) + " s (is the measurement running?)");
    }
    if (h.after_poll) h.after_poll(seconds_since(t0));
    if (stopped(h)) ended = h.stop ? "stopped" : "interrupted";
    if (o.max_seconds > 0.0 && seconds_since(t0) >= o.max_seconds) ended = "--max-seconds reached";
    if (seconds_since(t0) - last_print_s >= 1.0) {
      say(h, link_figures_line(rec.figures()));
      last_print_s = seconds_since(t0);
    }
    std::this_thread::sleep_until(poll_start + std::chrono::milliseconds(o.poll_ms));
  }
  if (!h.stop) std::signal(SIGINT, SIG_DFL);
  if (h.stop && h.stop->load() && o.start) http_get(base_url(o.address) + "/control?cmd=stop", o.timeout_ms);
  say(h, link_figures_line(rec.figures()));
  say(h, "live: the walk ended: " + ended);
  return {{"address", o.address}, {"ended", ended}, {"requests", requests}, {"failed_requests", failures},
          {"bad_replies", bad_replies}, {"link_losses", link.losses}, {"seconds", seconds_since(t0)}};
}

}  // namespace headway::phone
