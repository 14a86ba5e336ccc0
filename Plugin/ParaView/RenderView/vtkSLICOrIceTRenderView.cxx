#include "vtkSLICOrIceTRenderView.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkSLICSettings.h"

#include <cstdlib>
#include <cstring>

namespace
{
const char* const EnvironmentSwitch = "SLIC_COMPOSITE_EVERY_RENDER_VIEW";

// Catalyst reads no settings file, so an unchanged in-situ run turns SLIC on from its environment.
bool environmentSaysSLIC()
{
  const char* value = std::getenv(EnvironmentSwitch);
  if (!value || std::strcmp(value, "0") == 0)
  {
    return false;
  }
  if (std::strcmp(value, "1") != 0)
  {
    vtkGenericWarningMacro(<< EnvironmentSwitch << "=" << value << " is neither 0 nor 1; taken as 0");
    return false;
  }
  return true;
}

// Every rank makes the view together (IceT's synchronizer duplicates the communicator as it is
// made), so they can agree here: a rank compositing with IceT beside one with SLIC would hang.
bool everyRankCompositesWithSLIC()
{
  int wants = vtkSLICSettings::GetInstance()->GetCompositeEveryRenderView() || environmentSaysSLIC();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (ranks == 1)
  {
    return wants;
  }
  int wanting = 0;
  controller->AllReduce(&wants, &wanting, 1, vtkCommunicator::SUM_OP);
  if (wanting != 0 && wanting != ranks)
  {
    vtkGenericWarningMacro(<< wanting << " of " << ranks << " ranks would composite this RenderView with SLIC ("
                           << EnvironmentSwitch << " or the SLIC settings differ between ranks); all use IceT");
  }
  return wanting == ranks;
}
}

vtkSLICOrIceTRenderView* vtkSLICOrIceTRenderView::New()
{
  auto* view = new vtkSLICOrIceTRenderView(everyRankCompositesWithSLIC());
  view->InitializeObjectBase();
  return view;
}

vtkSLICOrIceTRenderView::vtkSLICOrIceTRenderView(bool compositeWithSLIC)
  : vtkSLICRenderView(compositeWithSLIC)
{
}

vtkSLICOrIceTRenderView::~vtkSLICOrIceTRenderView() = default;

void vtkSLICOrIceTRenderView::AboutToRenderOnLocalProcess(bool interactive)
{
  if (this->GetCompositesInParallel())
  {
    this->FollowTheSettings();
  }
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
}

// Every rank renders together and holds the same settings, so all of them change options in the
// same frame; the setters refuse a value outside its domain on every rank alike.
void vtkSLICOrIceTRenderView::FollowTheSettings()
{
  vtkSLICSettings* settings = vtkSLICSettings::GetInstance();
  if (settings->GetMTime() <= this->SettingsFollowed)
  {
    return;
  }
  this->SettingsFollowed = settings->GetMTime();
  this->SetCompositingAlgorithm(settings->GetCompositingAlgorithm());
  this->SetActivePixelEncoding(settings->GetActivePixelEncoding());
  this->SetAssignmentRule(settings->GetAssignmentRule());
  this->SetRadixK(settings->GetRadixK());
  this->SetCompression(settings->GetCompression());
  this->SetMarginPixels(settings->GetMarginPixels());
  this->SetFootprintCheck(settings->GetFootprintCheck());
}

void vtkSLICOrIceTRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
