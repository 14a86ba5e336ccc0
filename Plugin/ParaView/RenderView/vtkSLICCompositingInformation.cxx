#include "vtkSLICCompositingInformation.h"

#include "vtkClientServerStream.h"
#include "vtkObjectFactory.h"
#include "vtkSLICRenderView.h"

vtkStandardNewMacro(vtkSLICCompositingInformation);

vtkSLICCompositingInformation::vtkSLICCompositingInformation()
{
  // The host rank is the root; every rank's figures are already totals over ranks.
  this->RootOnly = 1;
}

void vtkSLICCompositingInformation::CopyFromObject(vtkObject* object)
{
  auto* view = vtkSLICRenderView::SafeDownCast(object);
  if (!view)
  {
    return;
  }
  this->CompositeTime = view->GetLastCompositeTime();
  this->BytesSent = view->GetLastBytesSent();
  this->BytesIntoHost = view->GetLastBytesIntoHost();
  this->CompositesInParallel = view->GetCompositesInParallel() ? 1 : 0;
  this->CompositingError = view->GetLastCompositingError();
  this->FrameStatus = view->GetLastFrameStatus();
  this->FallbackCount = view->GetFallbackCount();
  this->PixelsOutsideFootprint = view->GetLastPixelsOutsideFootprint();
  this->CompositingAlgorithm = view->GetCompositingAlgorithm();
  this->ActivePixelEncoding = view->GetActivePixelEncoding() ? 1 : 0;
  this->FootprintCheck = view->GetFootprintCheck() ? 1 : 0;
  this->PropertyError = view->GetLastPropertyError();
  this->ScheduleTime = view->GetLastScheduleTime();
  this->ExchangeTime = view->GetLastExchangeTime();
  this->BlendTime = view->GetLastBlendTime();
  this->CollectTime = view->GetLastCollectTime();
  this->AssignmentRule = view->GetAssignmentRule();
  this->RadixK = view->GetRadixK();
  this->MarginPixels = view->GetMarginPixels();
  this->Compression = view->GetCompression();
}

void vtkSLICCompositingInformation::CopyToStream(vtkClientServerStream* stream)
{
  stream->Reset();
  *stream << vtkClientServerStream::Reply << this->CompositeTime << this->BytesSent
          << this->BytesIntoHost << this->CompositesInParallel << this->CompositingError.c_str()
          << this->FrameStatus << this->FallbackCount << this->PixelsOutsideFootprint << this->CompositingAlgorithm
          << this->ActivePixelEncoding << this->FootprintCheck << this->PropertyError.c_str() << this->ScheduleTime
          << this->ExchangeTime << this->BlendTime << this->CollectTime << this->AssignmentRule << this->RadixK
          << this->MarginPixels << this->Compression
          << vtkClientServerStream::End;
}

void vtkSLICCompositingInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  const char* error = nullptr;
  const char* propertyError = nullptr;
  if (!stream->GetArgument(0, 0, &this->CompositeTime) || !stream->GetArgument(0, 1, &this->BytesSent) ||
    !stream->GetArgument(0, 2, &this->BytesIntoHost) ||
    !stream->GetArgument(0, 3, &this->CompositesInParallel) || !stream->GetArgument(0, 4, &error) ||
    !stream->GetArgument(0, 5, &this->FrameStatus) || !stream->GetArgument(0, 6, &this->FallbackCount) ||
    !stream->GetArgument(0, 7, &this->PixelsOutsideFootprint) ||
    !stream->GetArgument(0, 8, &this->CompositingAlgorithm) || !stream->GetArgument(0, 9, &this->ActivePixelEncoding) ||
    !stream->GetArgument(0, 10, &this->FootprintCheck) || !stream->GetArgument(0, 11, &propertyError) ||
    !stream->GetArgument(0, 12, &this->ScheduleTime) || !stream->GetArgument(0, 13, &this->ExchangeTime) ||
    !stream->GetArgument(0, 14, &this->BlendTime) || !stream->GetArgument(0, 15, &this->CollectTime) ||
    !stream->GetArgument(0, 16, &this->AssignmentRule) || !stream->GetArgument(0, 17, &this->RadixK) ||
    !stream->GetArgument(0, 18, &this->MarginPixels) || !stream->GetArgument(0, 19, &this->Compression))
  {
    vtkErrorMacro("malformed SLIC compositing statistics from the server");
    return;
  }
  this->CompositingError = error ? error : "";
  this->PropertyError = propertyError ? propertyError : "";
}

void vtkSLICCompositingInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositeTime: " << this->CompositeTime << "\n";
  os << indent << "BytesSent: " << this->BytesSent << "\n";
  os << indent << "BytesIntoHost: " << this->BytesIntoHost << "\n";
  os << indent << "CompositesInParallel: " << this->CompositesInParallel << "\n";
  os << indent << "CompositingError: " << this->CompositingError << "\n";
  os << indent << "FrameStatus: " << this->FrameStatus << "\n";
  os << indent << "FallbackCount: " << this->FallbackCount << "\n";
  os << indent << "PixelsOutsideFootprint: " << this->PixelsOutsideFootprint << "\n";
  os << indent << "CompositingAlgorithm: " << this->CompositingAlgorithm << "\n";
  os << indent << "ActivePixelEncoding: " << this->ActivePixelEncoding << "\n";
  os << indent << "FootprintCheck: " << this->FootprintCheck << "\n";
  os << indent << "PropertyError: " << this->PropertyError << "\n";
  os << indent << "ScheduleTime: " << this->ScheduleTime << "\n";
  os << indent << "ExchangeTime: " << this->ExchangeTime << "\n";
  os << indent << "BlendTime: " << this->BlendTime << "\n";
  os << indent << "CollectTime: " << this->CollectTime << "\n";
  os << indent << "AssignmentRule: " << this->AssignmentRule << "\n";
  os << indent << "RadixK: " << this->RadixK << "\n";
  os << indent << "MarginPixels: " << this->MarginPixels << "\n";
  os << indent << "Compression: " << this->Compression << "\n";
}
