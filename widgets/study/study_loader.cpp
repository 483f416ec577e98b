#include "widgets/study/study_loader.h"

#include "engine/common/input_error.h"

namespace intentscope::widgets {

StudyLoader::StudyLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<study::LoadedStudy>>();
}

StudyLoader::~StudyLoader() = default;

std::shared_ptr<study::LoadedStudy> StudyLoader::loadNow(const QString& dir) {
  return std::make_shared<study::LoadedStudy>(study::LoadStudy(dir.toStdString()));
}

QString StudyLoader::describe(const std::exception& error, const QString& what) {
  return tr("Cannot open the study %1:\n%2").arg(what, QString::fromUtf8(error.what()));
}

QString StudyLoader::stageName(std::string_view stage) {
  // The stages engine/importers and this loader report.
  if (stage == "reading") return tr("Reading the recording");
  if (stage == "aligning") return tr("Aligning the streams onto frames");
  if (stage == "deriving") return tr("Deriving grasps and segments");
  if (stage == "writing") return tr("Writing the study");
  if (stage == "loading") return tr("Loading the study");
  return QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
}

StudyLoader::Prepare StudyLoader::folder(const QString& dir) {
  return [dir](const ProgressReport&, const std::atomic<bool>*) { return std::filesystem::path(dir.toStdString()); };
}

void StudyLoader::load(const QString& dir) { loadPrepared(folder(dir), dir); }

void StudyLoader::loadPrepared(Prepare prepare, const QString& description) {
  m_job.start([this, prepare = std::move(prepare), description](const BackgroundJob::Context& job) {
    const ProgressReport report = [this, job](std::size_t done, std::size_t total, std::string_view stage) {
      job.post([this, done = static_cast<int>(done), total = static_cast<int>(total), name = stageName(stage)] {
        emit progressed(done, total, name);
      });
    };
    std::shared_ptr<study::LoadedStudy> result;
    QString dir = description;
    QString error;
    try {
      const std::filesystem::path path = prepare(report, job.cancelFlag());
      report(0, 0, "loading");
      dir = QString::fromStdString(path.string());
      result = std::make_shared<study::LoadedStudy>(study::LoadStudy(path));
    } catch (const std::exception& e) {
      error = describe(e, dir);
    }
    job.deliver([this, dir, result, error] {
      if (result)
        emit loaded(dir, result);
      else
        emit failed(dir, error);
    });
  });
}

}  // namespace intentscope::widgets
