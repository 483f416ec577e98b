// Every catalogue in translations/ is what lupdate makes of the sources, and
// complete (issue 23): lupdate runs on the translated sources (the list
// widgets/CMakeLists.txt hands to qt_add_translations) into temporary copies
// of the .ts files, so a new tr() string that nobody translated, or an entry
// whose string left the sources, fails here — naming it — instead of landing.
// translations/ itself is never written. Locations (file and line) are not
// compared: they move with every edit above a string and only help
// translators.

#include <map>
#include <string>
#include <vector>
#include <tuple>

#include <QByteArray>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStringList>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <gtest/gtest.h>

namespace {

struct Entry {
  bool numerus = false;
  QString type;              ///< of <translation>: "", "unfinished", "vanished", "obsolete"
  QStringList translations;  ///< one, or the numerus forms
};
// context, source, comment (disambiguation)
using Key = std::tuple<QString, QString, QString>;
using Catalogue = std::map<Key, Entry>;

QString describe(const Key& key) {
  QString text = QStringLiteral("[%1] \"%2\"").arg(std::get<0>(key), std::get<1>(key));
  if (!std::get<2>(key).isEmpty()) text += QStringLiteral(" (%1)").arg(std::get<2>(key));
  return text;
}

/// The messages of a .ts file; a parse error fails the calling test.
Catalogue read(const QString& file) {
  Catalogue catalogue;
  QFile in(file);
  EXPECT_TRUE(in.open(QIODevice::ReadOnly)) << file.toStdString();
  QXmlStreamReader xml(&in);
  QString context;
  while (!xml.atEnd()) {
    // readNext, not readNextStartElement: that one reads on past the end.
    if (xml.readNext() != QXmlStreamReader::StartElement) continue;
    if (xml.name() == QLatin1String("context")) {
      context.clear();
    } else if (xml.name() == QLatin1String("name")) {
      context = xml.readElementText();
    } else if (xml.name() == QLatin1String("message")) {
      Entry entry;
      entry.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
      QString source, comment;
      while (xml.readNextStartElement()) {
        if (xml.name() == QLatin1String("source")) {
          source = xml.readElementText();
        } else if (xml.name() == QLatin1String("comment")) {
          comment = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation")) {
          entry.type = xml.attributes().value(QLatin1String("type")).toString();
          if (entry.numerus) {
            while (xml.readNextStartElement()) {
              if (xml.name() == QLatin1String("numerusform"))
                entry.translations << xml.readElementText();
              else
                xml.skipCurrentElement();
            }
          } else {
            entry.translations << xml.readElementText();
          }
        } else {
          xml.skipCurrentElement();  // location, extracomment, …
        }
      }
      catalogue[{context, source, comment}] = entry;
    }
  }
  EXPECT_FALSE(xml.hasError()) << file.toStdString() << ": " << xml.errorString().toStdString();
  return catalogue;
}

QStringList catalogueFiles() {
  return QString::fromUtf8(INTENTSCOPE_TS_FILES).split(QLatin1Char('|'), Qt::SkipEmptyParts);
}

bool isEnglish(const QString& file) { return QFileInfo(file).fileName() == QLatin1String("intentscope_en.ts"); }

/// The copy of `file` after lupdate, the way `update_translations` runs it.
Catalogue updated(const QString& file, QTemporaryDir& dir) {
  const QString copy = dir.filePath(QFileInfo(file).fileName());
  QFile::remove(copy);
  EXPECT_TRUE(QFile::copy(file, copy)) << file.toStdString();
  QFile::setPermissions(copy, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
  QProcess lupdate;
  lupdate.setProcessChannelMode(QProcess::MergedChannels);
  lupdate.start(QStringLiteral(INTENTSCOPE_LUPDATE),
                {QStringLiteral("-locations"), QStringLiteral("relative"),
                 QStringLiteral("@" INTENTSCOPE_CATALOGUE_SOURCES), QStringLiteral("-ts"), copy});
  EXPECT_TRUE(lupdate.waitForFinished(120000));
  EXPECT_EQ(lupdate.exitCode(), 0) << lupdate.readAll().toStdString();
  return read(copy);
}

class CatalogueTest : public ::testing::TestWithParam<std::string> {};

TEST(CatalogueListTest, TheThreeCataloguesAreChecked) {
  QStringList names;
  for (const QString& file : catalogueFiles()) names << QFileInfo(file).fileName();
  EXPECT_EQ(names, QStringList({"intentscope_de.ts", "intentscope_en.ts", "intentscope_ja.ts"}));
}

// The catalogue is what lupdate makes of it (no entry to add, none gone
// from the sources, nothing changed), and every entry is finished. English
// keeps only the plural forms: its other strings are the sources.
TEST_P(CatalogueTest, IsCompleteAndWhatLupdateMakesOfTheSources) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString file = QString::fromStdString(GetParam());
  const bool english = isEnglish(file);
  const Catalogue original = read(file);
  Catalogue fromSources = updated(file, dir);
  ASSERT_GT(fromSources.size(), 100u) << "lupdate found no strings: is " INTENTSCOPE_CATALOGUE_SOURCES " right?";
  if (english)
    std::erase_if(fromSources, [](const auto& item) {
      return !item.second.numerus && item.second.type == QLatin1String("unfinished");
    });

  QStringList problems;
  for (const auto& [key, entry] : fromSources) {
    if (entry.type == QLatin1String("unfinished"))
      problems << QStringLiteral("untranslated: %1").arg(describe(key));
    else if (entry.type == QLatin1String("vanished") || entry.type == QLatin1String("obsolete"))
      problems << QStringLiteral("no longer in the sources (delete it): %1").arg(describe(key));
    else if (!original.contains(key))
      problems << QStringLiteral("missing from the file: %1").arg(describe(key));
    else if (original.at(key).translations != entry.translations || original.at(key).type != entry.type)
      problems << QStringLiteral("changed by lupdate: %1").arg(describe(key));
  }
  for (const auto& [key, entry] : original) {
    if (fromSources.contains(key)) continue;
    problems << (english && !entry.numerus ? QStringLiteral("not a plural form (English keeps only those): %1")
                                           : QStringLiteral("not made by lupdate: %1"))
                    .arg(describe(key));
  }
  EXPECT_TRUE(problems.isEmpty())
      << QFileInfo(file).fileName().toStdString() << ": " << problems.size()
      << " entries to fix — run `cmake --build <build> --target update_translations`, translate (Qt Linguist or by "
         "hand), and delete what is gone:\n  "
      << problems.join(QStringLiteral("\n  ")).toStdString();
}

// A translation keeps the source's placeholders (%1, %n) and, where the
// source has an accelerator (&F), one of its own: a lost %2 silently drops a
// file name from a message, a lost & the keyboard access to a menu.
TEST_P(CatalogueTest, TranslationsKeepPlaceholdersAndAccelerators) {
  const QString file = QString::fromStdString(GetParam());
  static const QRegularExpression placeholder(QStringLiteral("%(?:L?\\d+|n)"));
  // "&X" but not "&&" (a literal ampersand), nor an HTML entity.
  static const QRegularExpression accelerator(QStringLiteral("(?<!&)&(?!&|[a-z]+;)\\S"));
  const auto placeholders = [](const QString& text) {
    QStringList found;
    for (const auto& match : placeholder.globalMatch(text)) found << match.captured();
    found.sort();
    found.removeDuplicates();
    return found;
  };
  QStringList problems;
  for (const auto& [key, entry] : read(file)) {
    const QString& source = std::get<1>(key);
    for (const QString& translation : entry.translations) {
      if (translation.isEmpty()) {
        problems << QStringLiteral("empty: %1").arg(describe(key));
        continue;
      }
      QStringList expected = placeholders(source);
      if (entry.numerus) expected.removeAll(QStringLiteral("%n"));  // a singular form may spell the number out
      QStringList got = placeholders(translation);
      if (entry.numerus) got.removeAll(QStringLiteral("%n"));
      if (got != expected)
        problems << QStringLiteral("placeholders %1 instead of %2: %3 → \"%4\"")
                        .arg(got.join(QLatin1Char(',')), expected.join(QLatin1Char(',')), describe(key), translation);
      if (accelerator.match(source).hasMatch() && !accelerator.match(translation).hasMatch())
        problems << QStringLiteral("no accelerator (&): %1 → \"%2\"").arg(describe(key), translation);
    }
  }
  EXPECT_TRUE(problems.isEmpty()) << QFileInfo(file).fileName().toStdString() << ":\n  "
                                  << problems.join(QStringLiteral("\n  ")).toStdString();
}

std::vector<std::string> catalogueParameters() {
  std::vector<std::string> files;
  for (const QString& file : catalogueFiles()) files.push_back(file.toStdString());
  return files;
}

INSTANTIATE_TEST_SUITE_P(Catalogues, CatalogueTest, ::testing::ValuesIn(catalogueParameters()),
                         [](const ::testing::TestParamInfo<std::string>& parameter) {
                           return QFileInfo(QString::fromStdString(parameter.param)).completeBaseName().toStdString();
                         });

}  // namespace
