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

void StudyLoader::load(const QString& dir) {
  loadPrepared([dir] { return std::filesystem::path(dir.toStdString()); }, dir);
}

void StudyLoader::loadPrepared(Prepare prepare, const QString& description) {
  m_job.start([this, prepare = std::move(prepare), description](const BackgroundJob::Context& job) {
    std::shared_ptr<study::LoadedStudy> result;
    QString dir = description;
    QString error;
    try {
      const std::filesystem::path path = prepare();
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
