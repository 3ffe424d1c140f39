//! Opening a device the way every driver does: instance (with validation when asked or when
//! `TMTECHS_VALIDATE=1`), then the chosen physical device.

use crate::vk::{Device, DeviceDesc, Instance, InstanceDesc, VkResult};
use std::sync::Arc;

/// Opens the device whose name contains `device_filter` (or the preferred one).
pub fn open(validate: bool, device_filter: Option<&str>) -> VkResult<Arc<Device>> {
    let instance = Instance::new(&InstanceDesc::headless(validate))?;
    Device::new(
        instance,
        &DeviceDesc {
            name_filter: device_filter.map(str::to_string),
            extensions: Vec::new(),
        },
    )
}
