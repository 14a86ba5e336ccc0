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
}

void vtkSLICCompositingInformation::CopyToStream(vtkClientServerStream* stream)
{
  stream->Reset();
  *stream << vtkClientServerStream::Reply << this->CompositeTime << this->BytesSent
          << this->BytesIntoHost << this->CompositesInParallel << this->CompositingError.c_str()
          << vtkClientServerStream::End;
}

void vtkSLICCompositingInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  const char* error = nullptr;
  if (!stream->GetArgument(0, 0, &this->CompositeTime) || !stream->GetArgument(0, 1, &this->BytesSent) ||
    !stream->GetArgument(0, 2, &this->BytesIntoHost) ||
    !stream->GetArgument(0, 3, &this->CompositesInParallel) || !stream->GetArgument(0, 4, &error))
  {
    vtkErrorMacro("malformed SLIC compositing statistics from the server");
    return;
  }
  this->CompositingError = error ? error : "";
}

void vtkSLICCompositingInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositeTime: " << this->CompositeTime << "\n";
  os << indent << "BytesSent: " << this->BytesSent << "\n";
  os << indent << "BytesIntoHost: " << this->BytesIntoHost << "\n";
  os << indent << "CompositesInParallel: " << this->CompositesInParallel << "\n";
  os << indent << "CompositingError: " << this->CompositingError << "\n";
}
