#include "FrameWriter.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace articulate
{
struct FrameWriter::Internals
{
  std::mutex Mutex;
  std::condition_variable NotEmpty, NotFull, Idle;
  std::deque<std::pair<std::string, CameraFrame>> Queue;
  std::vector<std::thread> Workers;
  std::size_t Capacity = 512;
  int Busy = 0;
  bool Stopping = false;
  long Written = 0;
  std::string Failure;

  static void WritePNG(const std::string& file, const CameraFrame& f)
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(f.Width, f.Height, 1);
    const int bytes = f.Bits > 8 ? 2 : 1;
    vtkSmartPointer<vtkDataArray> pixels;
    if (bytes == 1)
    {
      pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
    }
    else
    {
      pixels = vtkSmartPointer<vtkUnsignedShortArray>::New();
    }
    pixels->SetNumberOfTuples(static_cast<vtkIdType>(f.Width) * f.Height);
    auto* out = static_cast<std::uint8_t*>(pixels->GetVoidPointer(0));
    const std::size_t row = static_cast<std::size_t>(f.Width) * bytes;
    if (f.Pixels.size() < row * f.Height)
    {
      throw std::runtime_error(file + ": a frame of " + std::to_string(f.Pixels.size()) + " bytes for " +
        std::to_string(f.Width) + "x" + std::to_string(f.Height));
    }
    for (int j = 0; j < f.Height; ++j)
    {
      // VTK's row 0 is the image's bottom row.
      std::memcpy(out + static_cast<std::size_t>(j) * row, f.Pixels.data() + static_cast<std::size_t>(f.Height - 1 - j) * row, row);
    }
    image->GetPointData()->SetScalars(pixels);
    const std::string partial = file + ".part";
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetCompressionLevel(0); // 200 Hz: no time to deflate
    writer->SetFileName(partial.c_str());
    writer->Write();
    if (writer->GetErrorCode() || std::rename(partial.c_str(), file.c_str()) != 0)
    {
      std::remove(partial.c_str());
      throw std::runtime_error(file + ": cannot write (disk full?)");
    }
  }

  void Run()
  {
    for (;;)
    {
      std::pair<std::string, CameraFrame> job;
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->NotEmpty.wait(lock, [this] { return this->Stopping || !this->Queue.empty(); });
        if (this->Queue.empty())
        {
          return;
        }
        job = std::move(this->Queue.front());
        this->Queue.pop_front();
        ++this->Busy;
        this->NotFull.notify_one();
      }
      std::string failure;
      try
      {
        WritePNG(job.first, job.second);
      }
      catch (const std::exception& e)
      {
        failure = e.what();
      }
      std::lock_guard<std::mutex> lock(this->Mutex);
      --this->Busy;
      if (failure.empty())
      {
        ++this->Written;
      }
      else if (this->Failure.empty())
      {
        this->Failure = failure;
      }
      this->Idle.notify_all();
    }
  }
};

FrameWriter::FrameWriter(int threads, int queueSize)
  : Impl(new Internals)
{
  this->Impl->Capacity = static_cast<std::size_t>(std::max(1, queueSize));
  for (int t = 0; t < std::max(1, threads); ++t)
  {
    this->Impl->Workers.emplace_back([this] { this->Impl->Run(); });
  }
}

FrameWriter::~FrameWriter()
{
  {
    std::lock_guard<std::mutex> lock(this->Impl->Mutex);
    this->Impl->Stopping = true;
  }
  this->Impl->NotEmpty.notify_all();
  for (auto& w : this->Impl->Workers)
  {
    w.join();
  }
}

void FrameWriter::Write(const std::string& fileName, CameraFrame frame)
{
  auto& m = *this->Impl;
  std::unique_lock<std::mutex> lock(m.Mutex);
  if (!m.Failure.empty())
  {
    throw std::runtime_error(m.Failure);
  }
  m.NotFull.wait(lock, [&m] { return m.Queue.size() < m.Capacity; });
  m.Queue.emplace_back(fileName, std::move(frame));
  m.NotEmpty.notify_one();
}

void FrameWriter::Finish()
{
  auto& m = *this->Impl;
  std::unique_lock<std::mutex> lock(m.Mutex);
  m.Idle.wait(lock, [&m] { return m.Queue.empty() && m.Busy == 0; });
  if (!m.Failure.empty())
  {
    throw std::runtime_error(m.Failure);
  }
}

long FrameWriter::GetNumberOfWrittenFrames() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Written;
}
} // namespace articulate
