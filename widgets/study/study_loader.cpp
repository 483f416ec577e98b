#include "widgets/study/study_loader.h"

#include <QMetaObject>
#include <QPointer>
#include <QThread>

#include "engine/common/input_error.h"

namespace intentscope::widgets {

StudyLoader::StudyLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<study::LoadedStudy>>();
}

StudyLoader::~StudyLoader() {
  // The worker posts its result to this object: let it finish first.
  for (const QPointer<QThread>& worker : m_workers)
    if (worker) worker->wait();
}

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
  const int id = ++m_generation;
  m_running = id;
  QThread* worker = QThread::create([this, id, prepare = std::move(prepare), description] {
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
    QMetaObject::invokeMethod(this, [this, id, dir, result, error] {
      if (id != m_generation) return;  // cancelled or superseded
      m_running = -1;
      if (result) emit loaded(dir, result);
      else emit failed(dir, error);
    }, Qt::QueuedConnection);
  });
  connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  m_workers.removeAll(nullptr);
  m_workers.append(worker);
  worker->start(QThread::LowPriority);
}

void StudyLoader::cancel() {
  ++m_generation;
  m_running = -1;
}

}  // namespace intentscope::widgets
