<?xml version="1.0" encoding="utf-8"?>
<!-- hair: four cylinders as thick fibres (the hair BSDF's tangent is the shading frame's
     t, a cylinder's axis) above a floor, under a rectangle light and a dim sky: Mitsuba's
     default brown pigments; blonde pigments with rough lobes; sigma_a with scale and a
     steep scale tilt; a nearly clear fibre, named indices, smooth lobes. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 2.2, 4.2" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <emitter type="constant"><rgb name="radiance" value="0.15, 0.18, 0.25"/></emitter>
    <shape type="rectangle" id="light">
        <transform name="to_world">
            <scale value="0.8"/><rotate x="1" angle="120"/><translate value="0.6, 3.0, 1.5"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8, 7"/></emitter>
    </shape>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>

    <shape type="cylinder" id="brown">
        <point name="p0" x="-1.6" y="0.25" z="-0.6"/>
        <point name="p1" x="1.6" y="0.35" z="-0.9"/>
        <float name="radius" value="0.2"/>
        <bsdf type="hair"/>
    </shape>
    <shape type="cylinder" id="blonde">
        <point name="p0" x="-1.5" y="0.6" z="0.1"/>
        <point name="p1" x="1.5" y="0.9" z="0.3"/>
        <float name="radius" value="0.18"/>
        <bsdf type="hair">
            <float name="eumelanin" value="0.2"/>
            <float name="pheomelanin" value="0.4"/>
            <float name="longitudinal_roughness" value="0.5"/>
            <float name="azimuthal_roughness" value="0.6"/>
        </bsdf>
    </shape>
    <shape type="cylinder" id="absorbing">
        <point name="p0" x="-1.0" y="0.2" z="1.0"/>
        <point name="p1" x="1.2" y="1.3" z="0.7"/>
        <float name="radius" value="0.15"/>
        <bsdf type="hair">
            <rgb name="sigma_a" value="0.2, 0.25, 0.7"/>
            <float name="scale" value="2"/>
            <float name="scale_tilt" value="6"/>
        </bsdf>
    </shape>
    <shape type="cylinder" id="clear">
        <point name="p0" x="-1.3" y="1.35" z="-0.4"/>
        <point name="p1" x="1.0" y="1.0" z="0.2"/>
        <float name="radius" value="0.12"/>
        <bsdf type="hair">
            <float name="sigma_a" value="0.05"/>
            <string name="int_ior" value="water"/>
            <string name="ext_ior" value="vacuum"/>
            <float name="longitudinal_roughness" value="0.15"/>
            <float name="azimuthal_roughness" value="0.2"/>
        </bsdf>
    </shape>
</scene>
