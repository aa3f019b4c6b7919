// SPDX-License-Identifier: GPL-3.0-or-later
// resources/phyphox/headway.phyphox: well-formed XML whose sensors fill the buffers the live client asks for.
#include <gtest/gtest.h>

#include <QFile>
#include <QXmlStreamReader>
#include <map>
#include <set>
#include <string>

#include "headway/live/phyphox_protocol.hpp"

using namespace headway;

namespace {

struct Experiment {
  std::set<std::string> containers;
  std::map<std::string, std::map<std::string, std::string>> outputs;  ///< sensor type -> component -> buffer
  std::map<std::string, double> rate_hz;                              ///< sensor type -> rate
  std::map<std::string, bool> optional;                               ///< sensor type -> ignoreUnavailable
  std::string root, error;
};

Experiment read_experiment() {
  Experiment e;
  QFile f(HEADWAY_SOURCE_DIR "/resources/phyphox/headway.phyphox");
  if (!f.open(QIODevice::ReadOnly)) {
    e.error = "cannot open";
    return e;
  }
  QXmlStreamReader xml(&f);
  std::string sensor, component, element;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      element = xml.name().toString().toStdString();
      if (e.root.empty()) e.root = element;
      if (element == "sensor") {
        sensor = xml.attributes().value("type").toString().toStdString();
        e.rate_hz[sensor] = xml.attributes().value("rate").toDouble();
        e.optional[sensor] = xml.attributes().value("ignoreUnavailable") == QLatin1String("true");
      }
      if (element == "output") component = xml.attributes().value("component").toString().toStdString();
    } else if (xml.isCharacters() && !xml.isWhitespace()) {
      const std::string text = xml.text().toString().trimmed().toStdString();
      if (element == "container") e.containers.insert(text);
      if (element == "output") e.outputs[sensor][component] = text;
    } else if (xml.isEndElement()) {
      element.clear();
    }
  }
  if (xml.hasError()) e.error = xml.errorString().toStdString() + " at line " + std::to_string(xml.lineNumber());
  return e;
}

}  // namespace

TEST(PhyphoxExperiment, IsWellFormedAndDeclaresEveryBufferTheClientAsksFor) {
  const Experiment e = read_experiment();
  ASSERT_EQ(e.error, "");
  EXPECT_EQ(e.root, "phyphox");
  for (const auto& b : headway_phyphox_buffers()) {
    EXPECT_TRUE(e.containers.count(b.time)) << b.time;
    for (const auto& v : b.values) EXPECT_TRUE(e.containers.count(v)) << v;
  }
}

TEST(PhyphoxExperiment, EachSensorFillsItsBuffersAtTheRatePdrNeeds) {
  const Experiment e = read_experiment();
  ASSERT_EQ(e.error, "");
  const std::map<LiveSensor, std::string> type{{LiveSensor::accelerometer, "accelerometer"},
                                               {LiveSensor::gyroscope, "gyroscope"},
                                               {LiveSensor::magnetometer, "magnetic_field"},
                                               {LiveSensor::orientation, "attitude"}};
  for (const auto& b : headway_phyphox_buffers()) {
    const std::string& t = type.at(b.sensor);
    ASSERT_TRUE(e.outputs.count(t)) << t;
    const auto& out = e.outputs.at(t);
    EXPECT_EQ(out.at("t"), b.time) << t;
    // x, y, z in that order; the attitude's quaternion is (abs = w, x, y, z).
    const std::vector<std::string> components =
        b.sensor == LiveSensor::orientation ? std::vector<std::string>{"abs", "x", "y", "z"}
                                            : std::vector<std::string>{"x", "y", "z"};
    ASSERT_EQ(components.size(), b.values.size());
    for (std::size_t c = 0; c < components.size(); ++c) EXPECT_EQ(out.at(components[c]), b.values[c]) << t;
    EXPECT_GE(e.rate_hz.at(t), 50.0) << t;
    EXPECT_EQ(e.optional.at(t), !b.required) << t;  // phones without an attitude sensor still load it
  }
}
